#include "runtime/ppf/scene_surflets.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "runtime/common/error.h"

namespace kg {

void SceneSurflets::clear() {
  x.clear(), y.clear(), z.clear();
  nx.clear(), ny.clear(), nz.clear();
}

void SceneSurflets::push_back(const Eigen::Vector3f& p, const Eigen::Vector3f& n) {
  x.push_back(p.x()), y.push_back(p.y()), z.push_back(p.z());
  nx.push_back(n.x()), ny.push_back(n.y()), nz.push_back(n.z());
}

bool ScenePrepOptions::IsValid(std::string* error) const {
  std::ostringstream why;
  if (!(sampling_step >= 0) || !std::isfinite(sampling_step))
    why << "sampling_step must be >= 0, got " << sampling_step;
  else if (max_points < 1)
    why << "max_points must be >= 1, got " << max_points;
  else if (min_points < 0 || min_points > max_points)
    why << "min_points must be in [0, max_points = " << max_points << "], got " << min_points;
  else if (!(normal_radius > 0))
    why << "normal_radius must be positive, got " << normal_radius;
  else if (!(normal_radius_rel >= 0) || !std::isfinite(normal_radius_rel))
    why << "normal_radius_rel must be >= 0, got " << normal_radius_rel;
  else if (organised_window < 1 || organised_window > 15)
    why << "organised_window must be in [1, 15], got " << organised_window;
  else if (min_normal_neighbours < 3)
    why << "min_normal_neighbours must be >= 3, got " << min_normal_neighbours;
  else if (!viewpoint.allFinite())
    why << "viewpoint must be finite";
  if (why.tellp() == 0) return true;
  if (error) *error = why.str();
  return false;
}

namespace {

// Voxel keys of the valid points at `step`; returns the number of distinct voxels.
std::size_t CountVoxels(const PointCloud& cloud, const std::vector<int>& valid,
                        const Eigen::Vector3f& lo, float step, std::vector<std::uint64_t>* keys) {
  keys->resize(valid.size());
  const float inv = 1.0f / step;
  for (std::size_t k = 0; k < valid.size(); ++k) {
    const Eigen::Vector3f c = (cloud.points.col(valid[k]) - lo) * inv;
    const std::uint64_t ix = static_cast<std::uint64_t>(c.x()) & 0x1FFFFF;
    const std::uint64_t iy = static_cast<std::uint64_t>(c.y()) & 0x1FFFFF;
    const std::uint64_t iz = static_cast<std::uint64_t>(c.z()) & 0x1FFFFF;
    (*keys)[k] = ix | (iy << 21) | (iz << 42);
  }
  std::vector<std::uint64_t> sorted = *keys;
  std::sort(sorted.begin(), sorted.end());
  return static_cast<std::size_t>(std::unique(sorted.begin(), sorted.end()) - sorted.begin());
}

// Keeps, per voxel, the point nearest to the voxel centre.
void Subsample(const PointCloud& cloud, const std::vector<int>& valid, const Eigen::Vector3f& lo,
               float step, const std::vector<std::uint64_t>& keys, std::vector<int>* kept) {
  struct Item {
    std::uint64_t key;
    float d2;
    int index;
  };
  std::vector<Item> items(valid.size());
  for (std::size_t k = 0; k < valid.size(); ++k) {
    const Eigen::Vector3f c = (cloud.points.col(valid[k]) - lo) / step;
    const Eigen::Vector3f f = c - c.array().floor().matrix() - Eigen::Vector3f::Constant(0.5f);
    items[k] = {keys[k], f.squaredNorm(), valid[k]};
  }
  std::sort(items.begin(), items.end(), [](const Item& a, const Item& b) {
    return a.key != b.key ? a.key < b.key : (a.d2 != b.d2 ? a.d2 < b.d2 : a.index < b.index);
  });
  kept->clear();
  for (std::size_t k = 0; k < items.size(); ++k) {
    if (k == 0 || items[k].key != items[k - 1].key) kept->push_back(items[k].index);
  }
  std::sort(kept->begin(), kept->end());
}

// Unit normal of the neighbourhood (smallest principal direction), or false.
bool PcaNormal(const PointCloud& cloud, const std::vector<int>& nbrs, Eigen::Vector3f* n) {
  Eigen::Vector3f mean = Eigen::Vector3f::Zero();
  for (int j : nbrs) mean += cloud.points.col(j);
  mean /= static_cast<float>(nbrs.size());
  Eigen::Matrix3f cov = Eigen::Matrix3f::Zero();
  for (int j : nbrs) {
    const Eigen::Vector3f d = cloud.points.col(j) - mean;
    cov.noalias() += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f> eig;
  eig.computeDirect(cov);
  const Eigen::Vector3f v = eig.eigenvectors().col(0);
  if (!v.allFinite() || v.norm() < 0.5f) return false;
  *n = v.normalized();
  return true;
}

// Widest organised window, pixels either side.
constexpr int kMaxWindowPixels = 40;

// Angle between the rays of neighbouring pixels of an organised cloud
// (1 / fx of a pinhole camera), the median over up to 64 valid horizontal
// neighbours of the points listed; 0 when none is found. Points lie on
// their pixel's ray whatever their depth noise, so this is noise-free.
float PixelAngle(const PointCloud& cloud, const std::vector<int>& points,
                 const Eigen::Vector3f& viewpoint) {
  std::vector<float> angles;
  const std::size_t stride = std::max<std::size_t>(1, points.size() / 64);
  for (std::size_t k = 0; k < points.size(); k += stride) {
    const int i = points[k];
    if (i % cloud.width + 1 >= cloud.width || !cloud.valid(i + 1)) continue;
    const Eigen::Vector3f a = (cloud.points.col(i) - viewpoint).normalized();
    const Eigen::Vector3f b = (cloud.points.col(i + 1) - viewpoint).normalized();
    const float angle = std::atan2(a.cross(b).norm(), a.dot(b));
    if (std::isfinite(angle) && angle > 0) angles.push_back(angle);
  }
  if (angles.empty()) return 0.0f;
  std::nth_element(angles.begin(), angles.begin() + angles.size() / 2, angles.end());
  return angles[angles.size() / 2];
}

}  // namespace

ScenePrepSummary PrepareSceneSurflets(const PointCloud& cloud, const std::vector<int>* indices,
                                      const ScenePrepOptions& options, ScenePrepWorkspace& ws,
                                      SceneSurflets* out) {
  std::string why;
  KG_CHECK_ARG(options.IsValid(&why), "options: ", why);
  KG_CHECK_ARG(out != nullptr, "out must not be null");
  KG_CHECK_ARG(cloud.width * cloud.height == cloud.size() || !cloud.organised(),
               "organised cloud of ", cloud.width, " x ", cloud.height, " pixels has ",
               cloud.size(), " points");
  ScenePrepSummary summary;
  out->clear();
  ws.valid.clear();
  const Eigen::Index n = cloud.size();
  if (indices) {
    for (int i : *indices) {
      KG_CHECK_ARG(i >= 0 && i < n, "index ", i, " out of range [0, ", n, ")");
      if (cloud.valid(i)) ws.valid.push_back(i);
    }
  } else {
    for (Eigen::Index i = 0; i < n; ++i) {
      if (cloud.valid(i)) ws.valid.push_back(static_cast<int>(i));
    }
  }
  summary.input_points = static_cast<int>(ws.valid.size());
  if (ws.valid.empty()) return summary;

  // Subsample: voxels of sampling_step, coarser until the budget is met.
  const auto budget = static_cast<std::size_t>(options.max_points);
  const auto floor = static_cast<std::size_t>(options.min_points);
  if ((options.sampling_step <= 0 || ws.valid.size() <= floor) && ws.valid.size() <= budget) {
    ws.kept = ws.valid;
  } else {
    Eigen::Vector3f lo = cloud.points.col(ws.valid[0]), hi = lo;
    for (int i : ws.valid) {
      lo = lo.cwiseMin(cloud.points.col(i));
      hi = hi.cwiseMax(cloud.points.col(i));
    }
    float step = static_cast<float>(options.sampling_step);
    std::size_t count =
        step > 0 ? CountVoxels(cloud, ws.valid, lo, step, &ws.voxel_keys) : ws.valid.size();
    if (count > budget) {
      // A surface's voxel count falls as 1 / step^2: start from the two largest
      // box faces sampled at the budget, then correct by the count.
      const Eigen::Vector3f ext = (hi - lo).cwiseMax(1e-6f);
      const float area = std::max({ext.x() * ext.y(), ext.y() * ext.z(), ext.x() * ext.z()});
      step = std::max(step, std::sqrt(area / static_cast<float>(budget)));
      float best_step = 0;
      std::size_t best_count = 0;
      for (int iter = 0; iter < 8; ++iter) {
        count = CountVoxels(cloud, ws.valid, lo, step, &ws.voxel_keys);
        const double ratio = static_cast<double>(count) / static_cast<double>(budget);
        if (count <= budget && count > best_count) {
          best_count = count;
          best_step = step;
        }
        if (ratio <= 1.0 && ratio > 0.93) break;
        step *= static_cast<float>(std::sqrt(ratio) * (ratio > 1.0 ? 1.01 : 0.99));
      }
      if (best_count == 0) {  // never fitted: grow until it does
        best_step = step;
        while (CountVoxels(cloud, ws.valid, lo, best_step, &ws.voxel_keys) > budget)
          best_step *= 1.1f;
      }
      step = best_step;
      CountVoxels(cloud, ws.valid, lo, step, &ws.voxel_keys);
    } else if (count < floor) {
      // Too few: a surface's voxel count grows as 1 / step^2; a few
      // corrections, keeping the last step whose count fits the budget.
      float fitted = step;
      for (int iter = 0; iter < 4 && count < floor; ++iter) {
        const double ratio = static_cast<double>(count) / static_cast<double>(floor);
        step *= static_cast<float>(std::max(0.5, std::sqrt(ratio) * 0.98));
        count = CountVoxels(cloud, ws.valid, lo, step, &ws.voxel_keys);
        if (count <= budget) fitted = step;
      }
      if (fitted != step) {
        step = fitted;
        CountVoxels(cloud, ws.valid, lo, step, &ws.voxel_keys);
      }
    }
    Subsample(cloud, ws.valid, lo, step, ws.voxel_keys, &ws.kept);
    summary.voxel_step = step;
  }

  const double step = std::max(options.sampling_step, summary.voxel_step);
  summary.normal_radius = std::max(options.normal_radius, options.normal_radius_rel * step);
  const auto orient = [&](const Eigen::Vector3f& p, Eigen::Vector3f nrm) {
    return nrm.dot(options.viewpoint - p) < 0 ? Eigen::Vector3f(-nrm) : nrm;
  };
  if (cloud.has_normals()) {
    summary.used_cloud_normals = true;
    for (int i : ws.kept) {
      const Eigen::Vector3f nrm = cloud.normals.col(i);
      const float len = nrm.norm();
      if (!std::isfinite(len) || len < 0.5f) continue;
      out->push_back(cloud.points.col(i), orient(cloud.points.col(i), nrm / len));
    }
  } else if (cloud.organised()) {
    // The window spans the radius at each point's range, sampled every
    // `stride` pixels so that about (2w + 1)^2 pixels enter the PCA whatever
    // the radius: a wide, sparse patch averages the axial noise out.
    const float radius = static_cast<float>(summary.normal_radius);
    const float r2 = radius * radius;
    const float pitch = PixelAngle(cloud, ws.kept, options.viewpoint);
    const int w = options.organised_window;
    for (int i : ws.kept) {
      const Eigen::Vector3f p = cloud.points.col(i);
      const float range = (p - options.viewpoint).norm();
      const int half = pitch > 0 ? std::clamp(static_cast<int>(std::ceil(radius / (range * pitch))),
                                              w, kMaxWindowPixels)
                                 : w;
      const int stride = std::max(1, (half + w - 1) / w);
      const int u = i % cloud.width, v = i / cloud.width;
      ws.neighbours.clear();
      for (int dv = -(half / stride) * stride; dv <= half; dv += stride) {
        const int vv = v + dv;
        if (vv < 0 || vv >= cloud.height) continue;
        for (int du = -(half / stride) * stride; du <= half; du += stride) {
          const int uu = u + du;
          if (uu < 0 || uu >= cloud.width) continue;
          const int j = vv * cloud.width + uu;
          if (cloud.valid(j) && (cloud.points.col(j) - p).squaredNorm() <= r2)
            ws.neighbours.push_back(j);
        }
      }
      Eigen::Vector3f nrm;
      if (static_cast<int>(ws.neighbours.size()) < options.min_normal_neighbours) continue;
      if (!PcaNormal(cloud, ws.neighbours, &nrm)) continue;
      out->push_back(p, orient(p, nrm));
    }
  } else {
    const float radius = static_cast<float>(summary.normal_radius);
    ws.valid_points.resize(3, static_cast<Eigen::Index>(ws.valid.size()));
    for (std::size_t k = 0; k < ws.valid.size(); ++k)
      ws.valid_points.col(k) = cloud.points.col(ws.valid[k]);
    ws.tree = KdTree3f(ws.valid_points);
    const std::size_t cap = static_cast<std::size_t>((2 * options.organised_window + 1) *
                                                     (2 * options.organised_window + 1));
    for (int i : ws.kept) {
      const Eigen::Vector3f p = cloud.points.col(i);
      ws.neighbours.clear();
      ws.tree.Radius(p, radius, &ws.neighbours);
      if (static_cast<int>(ws.neighbours.size()) < options.min_normal_neighbours) continue;
      // A dense neighbourhood is thinned evenly to about as many points as
      // an organised window holds (the radius query returns them unordered).
      const std::size_t stride = std::max<std::size_t>(1, ws.neighbours.size() / cap);
      std::size_t used = 0;
      for (std::size_t k = 0; k < ws.neighbours.size(); k += stride)
        ws.neighbours[used++] = ws.valid[ws.neighbours[k]];
      ws.neighbours.resize(used);
      Eigen::Vector3f nrm;
      if (!PcaNormal(cloud, ws.neighbours, &nrm)) continue;
      out->push_back(p, orient(p, nrm));
    }
  }
  summary.kept_points = out->size();
  return summary;
}

}  // namespace kg
