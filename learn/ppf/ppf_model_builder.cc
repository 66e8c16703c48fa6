#include "learn/ppf/ppf_model_builder.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <sstream>

#include "learn/ppf/surflet_sampling.h"
#include "runtime/common/error.h"

namespace kg {

bool PpfBuildOptions::IsValid(std::string* error) const {
  std::ostringstream why;
  if (!(sampling_step_rel > 0.005) || sampling_step_rel > 0.5) {
    why << "sampling_step_rel must be in (0.005, 0.5], got " << sampling_step_rel;
  } else if (!(distance_step_rel > 0.005) || distance_step_rel > 0.5) {
    why << "distance_step_rel must be in (0.005, 0.5], got " << distance_step_rel;
  } else if (num_angle_bins < 2 || num_angle_bins > 180) {
    why << "num_angle_bins must be in [2, 180], got " << num_angle_bins;
  } else if (num_alpha_bins < 4 || num_alpha_bins > 360) {
    why << "num_alpha_bins must be in [4, 360], got " << num_alpha_bins;
  } else if (!(refine_step_rel > 0.002) || refine_step_rel > 0.5) {
    why << "refine_step_rel must be in (0.002, 0.5], got " << refine_step_rel;
  } else if (!(normal_angle > 0) || normal_angle > M_PI) {
    why << "normal_angle must be in (0, pi], got " << normal_angle;
  } else if (!(d_th_rel > 0)) {
    why << "d_th_rel must be positive, got " << d_th_rel;
  } else if (!(alpha_th > 0) || alpha_th > M_PI) {
    why << "alpha_th must be in (0, pi], got " << alpha_th;
  }
  if (why.tellp() == 0) return true;
  if (error) *error = why.str();
  return false;
}

std::string PpfBuildSummary::BriefReport() const {
  char buf[512];
  std::snprintf(
      buf, sizeof(buf),
      "%s mode: %d surflets (%d rows), %d keys, %lld of %lld pairs stored (%.1f%% discarded), "
      "%d refine surflets, diameter %.1f mm, %.2f s; %s",
      std::string(ToString(mode)).c_str(), surflets, rows, keys,
      static_cast<long long>(pairs_stored), static_cast<long long>(pairs_total),
      100.0 * discarded_fraction, refine_surflets, 1000.0 * diameter, seconds,
      quantisation.c_str());
  return buf;
}

namespace {

struct Pair {
  std::uint32_t key;
  std::uint16_t row;
  std::uint16_t target;
  std::uint16_t phi;
};

// What the redundancy test needs of a row reference, in double.
struct RowGeometry {
  Eigen::Vector3d p;
  Eigen::Matrix3d R_gO;
  double rho, z;
};

class RedundancyTest {
 public:
  RedundancyTest(const std::vector<RowGeometry>& geo, double d_th, double alpha_th)
      : geo_(geo),
        d_th_(d_th),
        cos_tilt_(std::cos(alpha_th)),
        tilt_chord_(2.0 * std::sin(0.5 * alpha_th)) {}

  // True when pair b is a rotation about z of pair a (within the thresholds).
  // The translation of the aligning transform X is measured in a frame on
  // the z axis at the height of a's reference, c = (0, 0, z_a): t = X(c) - c,
  // so the test does not depend on where along the axis the origin sits.
  bool operator()(const Pair& a, const Pair& b) const {
    const RowGeometry& A = geo_[a.row];
    const RowGeometry& B = geo_[b.row];
    // Necessary condition (exact): X maps A's reference onto B's, so with
    // |t| < d_th and a tilt below alpha_th the (rho, z) of the references
    // differ by less than d_th + tilt_chord |p_A - c| (= d_th + tilt_chord rho_A).
    const double bound = d_th_ + tilt_chord_ * A.rho;
    const double drho = B.rho - A.rho, dz = B.z - A.z;
    if (drho * drho + dz * dz >= bound * bound) return false;
    const double alpha = PhiRadians(static_cast<std::uint16_t>(b.phi - a.phi));
    const double c = std::cos(alpha), s = std::sin(alpha);
    Eigen::Matrix3d Rx;
    Rx << 1, 0, 0, 0, c, -s, 0, s, c;
    const Eigen::Matrix3d R = B.R_gO.transpose() * Rx * A.R_gO;
    if (R(2, 2) < cos_tilt_) return false;
    // X(p) = R (p - p_A) + p_B, so X(c) - c = R (c - p_A) + p_B - c.
    const Eigen::Vector3d centre(0.0, 0.0, A.z);
    return (R * (centre - A.p) + B.p - centre).squaredNorm() < d_th_ * d_th_;
  }

 private:
  const std::vector<RowGeometry>& geo_;
  double d_th_, cos_tilt_, tilt_chord_;
};

}  // namespace

PpfBuildResult BuildPpfModelFromSurflets(const Surflets& surflets, const Surflets& refine,
                                         double diameter, Symmetry symmetry,
                                         const std::string& name, const PpfBuildOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  std::string why;
  KG_CHECK_ARG(options.IsValid(&why), "options: ", why);
  KG_CHECK_ARG(diameter > 0 && std::isfinite(diameter), "diameter must be positive, got ",
               diameter);
  KG_CHECK_ARG(surflets.size() >= 2, "need at least 2 surflets, got ", surflets.size());
  KG_CHECK_ARG(surflets.size() <= 65535, "at most 65535 surflets, got ", surflets.size());
  const PpfMode mode = options.mode.value_or(
      symmetry == Symmetry::kContinuousZ ? PpfMode::kSymmetric : PpfMode::kDrost);
  KG_CHECK_ARG(mode != PpfMode::kSymmetric || symmetry == Symmetry::kContinuousZ,
               "symmetric mode needs an object symmetric about z");

  PpfModelData data;
  data.name = name;
  data.symmetry = symmetry;
  data.mode = mode;
  data.diameter = diameter;
  PpfQuantisation& q = data.quantisation;
  q.distance_step = static_cast<float>(options.distance_step_rel * diameter);
  q.num_distance_bins = static_cast<int>(std::floor(1.0 / options.distance_step_rel)) + 1;
  q.num_angle_bins = options.num_angle_bins;
  q.num_alpha_bins = options.num_alpha_bins;
  KG_CHECK_ARG(q.IsValid(&why), "quantisation: ", why);

  const int n = static_cast<int>(surflets.size());
  data.points = surflets.points.cast<float>();
  data.normals.resize(3, n);
  for (int i = 0; i < n; ++i)
    data.normals.col(i) = surflets.normals.col(i).normalized().cast<float>();
  data.refine_points = refine.points.cast<float>();
  data.refine_normals.resize(3, refine.size());
  for (Eigen::Index i = 0; i < refine.size(); ++i) {
    data.refine_normals.col(i) = refine.normals.col(i).normalized().cast<float>();
  }

  // Accumulator rows. Drost mode: one per surflet. Symmetric mode: every
  // surflet rotated about z onto the x-z meridian (a pair and its z-rotation
  // are the same pair for the object), then references closer than d_th / 2
  // with normals within alpha_th / 2 share a row.
  const double d_th = options.d_th_rel * diameter;
  const bool symmetric = mode == PpfMode::kSymmetric;
  std::vector<Eigen::Matrix3f> Q(n, Eigen::Matrix3f::Identity());  // R_canonical_O per surflet
  std::vector<int> row_of(n);
  std::vector<Eigen::Vector3f> row_p, row_n;
  if (symmetric) {
    const float d_row = static_cast<float>(0.5 * d_th);
    const float cos_row = static_cast<float>(std::cos(0.5 * options.alpha_th));
    for (int i = 0; i < n; ++i) {
      const float theta = std::atan2(data.points(1, i), data.points(0, i));
      Q[i] = Eigen::AngleAxisf(-theta, Eigen::Vector3f::UnitZ()).toRotationMatrix();
      const Eigen::Vector3f p = Q[i] * data.points.col(i), nn = Q[i] * data.normals.col(i);
      int row = -1;
      for (std::size_t k = 0; k < row_p.size() && row < 0; ++k) {
        if ((row_p[k] - p).norm() < d_row && row_n[k].dot(nn) > cos_row) row = static_cast<int>(k);
      }
      if (row < 0) {
        row = static_cast<int>(row_p.size());
        row_p.push_back(p);
        row_n.push_back(nn.normalized());
      }
      row_of[i] = row;
    }
  } else {
    for (int i = 0; i < n; ++i) {
      row_of[i] = i;
      row_p.push_back(data.points.col(i));
      row_n.push_back(data.normals.col(i));
    }
  }
  const int num_rows = static_cast<int>(row_p.size());
  std::vector<PpfReference> row_refs(num_rows);
  for (int k = 0; k < num_rows; ++k) row_refs[k] = MakeReference(row_p[k], row_n[k]);

  // Every ordered pair with a valid key. The key is that of the sampled
  // pair; the planar angle is measured from the pair's row reference.
  std::vector<PpfReference> refs(n);
  for (int i = 0; i < n; ++i) refs[i] = MakeReference(data.points.col(i), data.normals.col(i));
  std::vector<Pair> pairs;
  pairs.reserve(static_cast<std::size_t>(n) * (n - 1));
  for (int r = 0; r < n; ++r) {
    const PpfReference& row_ref = row_refs[row_of[r]];
    for (int t = 0; t < n; ++t) {
      if (t == r) continue;
      const PpfPairFeature f =
          ComputePairFeature(refs[r], data.points.col(t), data.normals.col(t), q);
      if (f.key == kInvalidPpfKey) continue;
      const std::uint16_t phi = symmetric ? ComputePairFeature(row_ref, Q[r] * data.points.col(t),
                                                               Q[r] * data.normals.col(t), q)
                                                .phi
                                          : f.phi;
      pairs.push_back(
          Pair{f.key, static_cast<std::uint16_t>(row_of[r]), static_cast<std::uint16_t>(t), phi});
    }
  }
  data.stats.pairs_total = static_cast<std::int64_t>(pairs.size());
  data.stats.sampling_step = options.sampling_step_rel * diameter;
  data.stats.refine_step = options.refine_step_rel * diameter;
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) {
    if (a.key != b.key) return a.key < b.key;
    if (a.row != b.row) return a.row < b.row;
    return a.phi != b.phi ? a.phi < b.phi : a.target < b.target;
  });

  // Entries per key; in symmetric mode only the representatives, weighted.
  struct Kept {
    std::uint16_t row;
    std::uint16_t phi;
    std::uint32_t weight;
  };
  std::vector<Kept> kept;
  std::vector<std::uint32_t> keys, offsets{0};
  std::vector<RowGeometry> geo(num_rows);
  for (int k = 0; k < num_rows; ++k) {
    const Eigen::Vector3d p = row_p[k].cast<double>();
    geo[k] = RowGeometry{p, row_refs[k].R_gS.cast<double>(), std::hypot(p.x(), p.y()), p.z()};
  }
  const RedundancyTest redundant(geo, d_th, options.alpha_th);
  std::vector<Pair> reps;
  std::vector<std::uint32_t> rep_weight;
  for (std::size_t begin = 0; begin < pairs.size();) {
    std::size_t end = begin;
    while (end < pairs.size() && pairs[end].key == pairs[begin].key) ++end;
    reps.clear();
    rep_weight.clear();
    for (std::size_t i = begin; i < end; ++i) {
      bool merged = false;
      if (symmetric) {
        for (std::size_t k = 0; k < reps.size(); ++k) {
          if (rep_weight[k] < 65535 && redundant(reps[k], pairs[i])) {
            ++rep_weight[k];
            merged = true;
            break;
          }
        }
      }
      if (!merged) {
        reps.push_back(pairs[i]);
        rep_weight.push_back(1);
      }
    }
    // Stored in order of phi, so that consecutive votes of one lookup go to
    // different accumulator rows (no chains of increments of one cell).
    const std::size_t first = kept.size();
    for (std::size_t k = 0; k < reps.size(); ++k)
      kept.push_back(Kept{reps[k].row, reps[k].phi, rep_weight[k]});
    std::sort(kept.begin() + first, kept.end(), [](const Kept& a, const Kept& b) {
      return a.phi != b.phi ? a.phi < b.phi : a.row < b.row;
    });
    keys.push_back(pairs[begin].key);
    offsets.push_back(static_cast<std::uint32_t>(kept.size()));
    begin = end;
  }

  // Rows that some entry uses, renumbered.
  std::vector<int> used(num_rows, -1);
  for (const Kept& k : kept) used[k.row] = 0;
  int num_used = 0;
  for (int k = 0; k < num_rows; ++k) {
    if (used[k] >= 0) used[k] = num_used++;
  }
  data.row_points.resize(3, num_used);
  data.row_normals.resize(3, num_used);
  for (int k = 0; k < num_rows; ++k) {
    if (used[k] < 0) continue;
    data.row_points.col(used[k]) = row_p[k];
    data.row_normals.col(used[k]) = row_n[k];
  }
  data.entries.reserve(kept.size());
  for (const Kept& k : kept) {
    data.entries.push_back(PpfEntry{static_cast<std::uint32_t>(used[k.row]), k.phi,
                                    static_cast<std::uint16_t>(k.weight)});
  }
  data.keys = std::move(keys);
  data.offsets = std::move(offsets);
  data.stats.pairs_stored = static_cast<std::int64_t>(data.entries.size());
  data.stats.d_th = symmetric ? d_th : 0.0;
  data.stats.alpha_th = symmetric ? options.alpha_th : 0.0;

  PpfBuildSummary summary;
  summary.mode = mode;
  summary.diameter = diameter;
  summary.surflets = n;
  summary.rows = static_cast<int>(data.row_points.cols());
  summary.keys = static_cast<int>(data.keys.size());
  summary.pairs_total = data.stats.pairs_total;
  summary.pairs_stored = data.stats.pairs_stored;
  summary.discarded_fraction = data.stats.discarded_fraction();
  summary.refine_surflets = static_cast<int>(refine.size());
  char quant[256];
  std::snprintf(
      quant, sizeof(quant), "distance step %.2f mm (%.3f diam), %d angle bins, %d alpha bins",
      1000.0 * q.distance_step, options.distance_step_rel, q.num_angle_bins, q.num_alpha_bins);
  summary.quantisation = quant;
  if (mode == PpfMode::kSymmetric) {
    char th[128];
    std::snprintf(th, sizeof(th), ", d_th %.2f mm (%.3f diam), alpha_th %.1f deg",
                  1000.0 * data.stats.d_th, options.d_th_rel, options.alpha_th * 180.0 / M_PI);
    summary.quantisation += th;
  }
  PpfModel model(std::move(data));
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return PpfBuildResult{std::move(model), summary};
}

PpfBuildResult BuildPpfModel(const TriangleMesh& mesh, Symmetry symmetry, const std::string& name,
                             const PpfBuildOptions& options) {
  std::string why;
  KG_CHECK_ARG(options.IsValid(&why), "options: ", why);
  KG_CHECK_ARG(!mesh.empty(), "mesh has no faces");
  const auto start = std::chrono::steady_clock::now();
  const double diameter = MeshDiameter(mesh);
  KG_CHECK_ARG(diameter > 0, "mesh has zero extent");
  std::mt19937 rng(options.seed);
  const Surflets surflets =
      SampleSurfletsEvenly(mesh, options.sampling_step_rel * diameter, options.normal_angle, rng);
  const Surflets refine =
      SampleSurfletsEvenly(mesh, options.refine_step_rel * diameter, options.normal_angle, rng);
  PpfBuildResult result =
      BuildPpfModelFromSurflets(surflets, refine, diameter, symmetry, name, options);
  result.summary.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace kg
