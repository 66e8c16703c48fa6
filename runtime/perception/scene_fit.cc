#include "runtime/perception/scene_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "runtime/common/error.h"
#include "runtime/ppf/kd_tree.h"

namespace kg {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr int kMaxSpacingTreePoints = 20000;
constexpr int kSpacingSamples = 64;
constexpr int kMaxImageBins = 512 * 512;

// Stride that keeps at most `budget` of `n` items.
Eigen::Index Stride(Eigen::Index n, int budget) {
  return budget > 0 && n > budget ? (n + budget - 1) / budget : 1;
}

// Median distance from a sample of the points to their nearest neighbour.
double MedianSpacing(const Eigen::Matrix3Xf& points) {
  const Eigen::Index n = points.cols();
  if (n < 2) return 0;
  const Eigen::Index stride = Stride(n, kMaxSpacingTreePoints);
  Eigen::Matrix3Xf kept(3, (n + stride - 1) / stride);
  for (Eigen::Index i = 0, k = 0; i < n; i += stride, ++k) kept.col(k) = points.col(i);
  const KdTree3f tree(kept);
  std::vector<int> near;
  std::vector<float> spacing;
  const Eigen::Index sample_stride = Stride(kept.cols(), kSpacingSamples);
  for (Eigen::Index i = 0; i < kept.cols(); i += sample_stride) {
    near.clear();
    tree.Radius(kept.col(i), 0.02f, &near);
    float best = kInf;
    for (const int j : near) {
      const float d = (kept.col(j) - kept.col(i)).norm();
      if (d > 0 && d < best) best = d;
    }
    if (best < kInf) spacing.push_back(best);
  }
  if (spacing.empty()) return 0.02;
  std::nth_element(spacing.begin(), spacing.begin() + spacing.size() / 2, spacing.end());
  return spacing[spacing.size() / 2];
}

// The value at fraction q of the sorted values (reorders them).
float Percentile(std::vector<float>& values, double q) {
  const std::size_t k = std::min(values.size() - 1, static_cast<std::size_t>(q * values.size()));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

}  // namespace

bool SceneFitOptions::IsValid(std::string* error) const {
  std::ostringstream why;
  if (!(tolerance > 0))
    why << "tolerance must be > 0, got " << tolerance;
  else if (!(depth_tolerance_factor >= 1))
    why << "depth_tolerance_factor must be >= 1, got " << depth_tolerance_factor;
  else if (max_model_points < 1 || max_cluster_points < 1)
    why << "max_model_points and max_cluster_points must be >= 1";
  else if (!(height_tolerance >= 0) || !(height_tolerance_rel >= 0) || !(max_sink >= 0))
    why << "height_tolerance, height_tolerance_rel and max_sink must not be negative";
  else if (!(max_sunk_fraction >= 0 && max_sunk_fraction <= 1))
    why << "max_sunk_fraction must be in [0, 1], got " << max_sunk_fraction;
  else if (min_observed < 1)
    why << "min_observed must be >= 1, got " << min_observed;
  else if (!(extent_tolerance >= 0) || !(extent_tolerance_rel >= 0))
    why << "extent_tolerance and extent_tolerance_rel must not be negative";
  if (why.tellp() == 0) return true;
  if (error) *error = why.str();
  return false;
}

SceneFitter::SceneFitter(const PointCloud& cloud, const std::vector<int>& cluster,
                         const Eigen::Vector3f& viewpoint,
                         const std::optional<Eigen::Hyperplane<float, 3>>& table, double reach)
    : viewpoint_(viewpoint), table_(table) {
  KG_CHECK_ARG(!cluster.empty(), "SceneFitter: empty cluster");
  KG_CHECK_ARG(reach >= 0, "SceneFitter: reach must not be negative");
  cluster_.resize(3, static_cast<Eigen::Index>(cluster.size()));
  std::vector<char> member(static_cast<std::size_t>(cloud.size()), 0);
  Eigen::Vector3f centroid = Eigen::Vector3f::Zero();
  for (std::size_t k = 0; k < cluster.size(); ++k) {
    const int i = cluster[k];
    KG_CHECK_ARG(i >= 0 && i < cloud.size() && cloud.valid(i), "SceneFitter: cluster index ", i,
                 " is not a valid point of the cloud");
    cluster_.col(static_cast<Eigen::Index>(k)) = cloud.points.col(i);
    centroid += cloud.points.col(i);
    member[static_cast<std::size_t>(i)] = 1;
  }
  centroid /= static_cast<float>(cluster.size());
  forward_ = centroid - viewpoint_;
  if (forward_.norm() < 1e-6f) forward_ = Eigen::Vector3f::UnitZ();
  forward_.normalize();
  const Eigen::Vector3f helper =
      std::abs(forward_.x()) < 0.9f ? Eigen::Vector3f::UnitX() : Eigen::Vector3f::UnitY();
  right_ = forward_.cross(helper).normalized();
  down_ = forward_.cross(right_);
  depth_ = (centroid - viewpoint_).dot(forward_);
  spacing_ = MedianSpacing(cluster_);
  axis_[0] = right_;
  axis_[1] = down_;
  if (table_) {
    const Eigen::Vector3f across = forward_.cross(table_->normal());
    if (across.norm() > 0.1f) {
      axis_[0] = across.normalized();
      axis_[1] = axis_[0].cross(forward_);
    }
    std::vector<float> heights(cluster.size());
    for (std::size_t k = 0; k < cluster.size(); ++k)
      heights[k] = table_->signedDistance(cluster_.col(static_cast<Eigen::Index>(k)));
    cluster_top_ = Percentile(heights, 0.98);
    cluster_bottom_ = Percentile(heights, 0.02);
  }
  std::vector<float> across(cluster.size());
  for (int a = 0; a < 2; ++a) {
    for (std::size_t k = 0; k < cluster.size(); ++k)
      across[k] = Across(cluster_.col(static_cast<Eigen::Index>(k)), a);
    cluster_extent_[a] = Percentile(across, 0.99) - Percentile(across, 0.01);
  }

  // The cluster's extent in the image, widened by `reach` at its depth.
  float u0 = kInf, u1 = -kInf, v0 = kInf, v1 = -kInf;
  for (Eigen::Index k = 0; k < cluster_.cols(); ++k) {
    const Eigen::Vector3f d = cluster_.col(k) - viewpoint_;
    const float z = d.dot(forward_);
    if (z <= 0) continue;
    const float u = d.dot(right_) / z, v = d.dot(down_) / z;
    u0 = std::min(u0, u), u1 = std::max(u1, u), v0 = std::min(v0, v), v1 = std::max(v1, v);
  }
  const float margin = static_cast<float>(reach / std::max(depth_, 1e-3));
  u0 -= margin, u1 += margin, v0 -= margin, v1 += margin;
  for (Eigen::Index i = 0; i < cloud.size(); ++i) {
    if (!cloud.valid(i)) continue;
    const Eigen::Vector3f d = cloud.points.col(i) - viewpoint_;
    const float z = d.dot(forward_);
    if (z <= 0) continue;
    const float u = d.dot(right_) / z, v = d.dot(down_) / z;
    if (u < u0 || u > u1 || v < v0 || v > v1) continue;
    scene_.push_back({u, v, z, member[static_cast<std::size_t>(i)] != 0});
  }
}

float SceneFitter::Across(const Eigen::Vector3f& p, int k) const {
  const Eigen::Vector3f d = p - viewpoint_;
  const float z = d.dot(forward_);
  return static_cast<float>(depth_) * d.dot(axis_[k]) / std::max(z, 1e-3f);
}

SceneFit SceneFitter::Verify(const PpfModel& model, const Pose& X_SO,
                             const SceneFitOptions& options) const {
  std::string why;
  KG_CHECK_ARG(options.IsValid(&why), "SceneFitOptions: ", why);
  SceneFit out;
  const double refine_step =
      model.stats().refine_step > 0 ? model.stats().refine_step : model.stats().sampling_step;
  out.bin = std::max({2.0 * spacing_, 1.5 * refine_step, 0.002});
  float step = static_cast<float>(out.bin / std::max(depth_, 1e-3));
  const float tol = static_cast<float>(options.tolerance);
  const float depth_tol = static_cast<float>(options.tolerance * options.depth_tolerance_factor);

  // The model's surflets in S, facing the viewpoint, projected.
  const Eigen::Matrix3Xf& P = model.refine_points();
  const Eigen::Matrix3Xf& N = model.refine_normals();
  const Eigen::Matrix3f R = X_SO.linear().cast<float>();
  const Eigen::Vector3f t = X_SO.translation().cast<float>();
  const Eigen::Index stride = Stride(P.cols(), options.max_model_points);
  struct ModelPoint {
    float u, v, depth;
  };
  std::vector<ModelPoint> facing;
  float top = -kInf, bottom = kInf;
  Eigen::Vector2f lo(kInf, kInf), hi(-kInf, -kInf);
  int tested = 0, sunk = 0;
  for (Eigen::Index i = 0; i < P.cols(); i += stride) {
    const Eigen::Vector3f p = R * P.col(i) + t;
    ++tested;
    for (int a = 0; a < 2; ++a) {
      const float s = Across(p, a);
      lo[a] = std::min(lo[a], s);
      hi[a] = std::max(hi[a], s);
    }
    if (table_) {
      const float h = table_->signedDistance(p);
      top = std::max(top, h);
      bottom = std::min(bottom, h);
      if (h < -static_cast<float>(options.max_sink)) ++sunk;
    }
    const Eigen::Vector3f d = p - viewpoint_;
    const float z = d.dot(forward_);
    if (z <= 0 || (R * N.col(i)).dot(d) >= 0) continue;
    facing.push_back({d.dot(right_) / z, d.dot(down_) / z, z});
  }
  out.cluster_extent = cluster_extent_;
  if (tested > 0) out.model_extent = (hi - lo).cast<double>();
  for (int a = 0; a < 2; ++a) {
    out.extent_ok = out.extent_ok && out.cluster_extent[a] <=
                                         out.model_extent[a] * (1 + options.extent_tolerance_rel) +
                                             options.extent_tolerance;
  }
  if (table_) {
    out.model_top = top;
    out.cluster_top = cluster_top_;
    out.model_bottom = bottom;
    out.cluster_bottom = cluster_bottom_;
    out.sunk = tested > 0 ? static_cast<double>(sunk) / tested : 0.0;
    const double allowed = std::max(options.height_tolerance, options.height_tolerance_rel * top);
    out.size_ok = std::abs(top - cluster_top_) <= allowed &&
                  cluster_bottom_ >= bottom - options.height_tolerance &&
                  out.sunk <= options.max_sunk_fraction;
  }
  if (facing.empty()) return out;

  // The image over the model's extent (one bin of margin).
  float u0 = kInf, u1 = -kInf, v0 = kInf, v1 = -kInf;
  for (const ModelPoint& m : facing) {
    u0 = std::min(u0, m.u), u1 = std::max(u1, m.u), v0 = std::min(v0, m.v), v1 = std::max(v1, m.v);
  }
  const auto cells = [&](float s) {
    return std::pair<int, int>(static_cast<int>((u1 - u0) / s) + 3,
                               static_cast<int>((v1 - v0) / s) + 3);
  };
  while (static_cast<long long>(cells(step).first) * cells(step).second > kMaxImageBins) step *= 2;
  const int nu = cells(step).first, nv = cells(step).second;
  u0 -= step, v0 -= step;
  const auto bin_of = [&](float u, float v) -> int {
    const int i = static_cast<int>((u - u0) / step), j = static_cast<int>((v - v0) / step);
    return i >= 0 && i < nu && j >= 0 && j < nv ? j * nu + i : -1;
  };
  const std::size_t bins = static_cast<std::size_t>(nu) * static_cast<std::size_t>(nv);
  std::vector<float> model_front(bins, kInf), seen(bins, kInf), seen_cluster(bins, kInf);
  std::vector<char> front_is_cluster(bins, 0);
  for (const ModelPoint& m : facing) {
    const int b = bin_of(m.u, m.v);
    if (b >= 0) model_front[b] = std::min(model_front[b], m.depth);
  }
  for (const Projected& s : scene_) {
    const int b = bin_of(s.u, s.v);
    if (b < 0) continue;
    if (s.depth < seen[b]) {
      seen[b] = s.depth;
      front_is_cluster[b] = s.in_cluster ? 1 : 0;
    }
    if (s.in_cluster) seen_cluster[b] = std::min(seen_cluster[b], s.depth);
  }

  const float self_occlusion = std::max(tol, static_cast<float>(out.bin));
  int confirmed = 0, violated = 0, contradicted = 0;
  for (const ModelPoint& m : facing) {
    const int b = bin_of(m.u, m.v);
    if (b < 0 || m.depth > model_front[b] + self_occlusion) continue;
    ++out.visible;
    const int bi = b % nu, bj = b / nu;
    bool confirm = false, other = false, any = seen[b] < kInf;
    float nearest_seen = seen[b];
    for (int dj = -1; dj <= 1 && !confirm; ++dj) {
      for (int di = -1; di <= 1; ++di) {
        const int i = bi + di, j = bj + dj;
        if (i < 0 || i >= nu || j < 0 || j >= nv) continue;
        const std::size_t n = static_cast<std::size_t>(j * nu + i);
        if (std::abs(seen_cluster[n] - m.depth) <= tol) {
          confirm = true;
          break;
        }
        if (seen[n] < kInf) {
          if (!any) nearest_seen = seen[n];
          any = true;
          other = other || std::abs(seen[n] - m.depth) <= tol;
        }
      }
    }
    if (confirm) {
      ++confirmed;
    } else if (!any || other) {
      continue;  // no return near this line of sight, or another cluster's surface: no evidence
    } else if (nearest_seen > m.depth + depth_tol) {
      ++violated;  // the sensor saw through the model's surface
    } else if (nearest_seen < m.depth - tol && !(seen[b] < kInf && front_is_cluster[b])) {
      continue;  // hidden behind another object or the table
    } else {
      ++contradicted;  // the cluster's surface is elsewhere along this line of sight
    }
  }
  out.observed = confirmed + violated + contradicted;
  if (out.observed > 0) {
    out.support = static_cast<double>(confirmed) / out.observed;
    out.violation = static_cast<double>(violated) / out.observed + out.sunk;
  }

  // The share of the cluster the model explains.
  const Pose X_OS = X_SO.inverse();
  const Eigen::Matrix3f R_OS = X_OS.linear().cast<float>();
  const Eigen::Vector3f t_OS = X_OS.translation().cast<float>();
  const Eigen::Index cluster_stride = Stride(cluster_.cols(), options.max_cluster_points);
  int near = 0, total = 0;
  float d2 = 0;
  for (Eigen::Index k = 0; k < cluster_.cols(); k += cluster_stride) {
    ++total;
    if (model.refine_tree().Nearest(R_OS * cluster_.col(k) + t_OS, tol * tol, &d2) >= 0) ++near;
  }
  out.explained = total > 0 ? static_cast<double>(near) / total : 0.0;
  if (out.size_ok && out.extent_ok && out.observed >= options.min_observed)
    out.score = out.support * out.explained;
  return out;
}

}  // namespace kg
