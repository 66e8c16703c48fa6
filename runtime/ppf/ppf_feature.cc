#include "runtime/ppf/ppf_feature.h"

#include <sstream>

#include "runtime/ppf/simd/ppf_pair_loops.h"
#include "runtime/ppf/simd/ppf_vote_kernels.h"

namespace kg {

bool PpfQuantisation::IsValid(std::string* error) const {
  std::ostringstream why;
  if (!(distance_step > 0.0f) || !std::isfinite(distance_step)) {
    why << "distance_step must be positive, got " << distance_step;
  } else if (num_distance_bins < 1) {
    why << "num_distance_bins must be >= 1, got " << num_distance_bins;
  } else if (num_angle_bins < 2 || num_angle_bins > 180) {
    why << "num_angle_bins must be in [2, 180], got " << num_angle_bins;
  } else if (num_alpha_bins < 4 || num_alpha_bins > 360) {
    why << "num_alpha_bins must be in [4, 360], got " << num_alpha_bins;
  } else if (key_space() >= (1ull << 31)) {
    why << "key space num_distance_bins * num_angle_bins^3 = " << key_space() << " exceeds 2^31";
  }
  if (why.tellp() == 0) return true;
  if (error) *error = why.str();
  return false;
}

PpfKeyParts SplitKey(std::uint32_t key, const PpfQuantisation& q) {
  const std::uint32_t a = static_cast<std::uint32_t>(q.num_angle_bins);
  PpfKeyParts parts;
  parts.angle_nn = static_cast<int>(key % a);
  key /= a;
  parts.angle_nd2 = static_cast<int>(key % a);
  key /= a;
  parts.angle_nd1 = static_cast<int>(key % a);
  parts.distance_bin = static_cast<int>(key / a);
  return parts;
}

Eigen::Matrix3f AlignNormalToX(const Eigen::Vector3f& n) {
  const float sign = std::copysign(1.0f, n.z());
  const float a = -1.0f / (sign + n.z());
  const float b = n.x() * n.y() * a;
  Eigen::Matrix3f R;
  // (b1, b2, n) is right-handed, hence so is its cyclic permutation (n, b1, b2).
  R.row(0) = n.transpose();
  R.row(1) << 1.0f + sign * n.x() * n.x() * a, sign * b, -sign * n.x();
  R.row(2) << b, sign + n.y() * n.y() * a, -n.y();
  return R;
}

PpfReference MakeReference(const Eigen::Vector3f& p, const Eigen::Vector3f& n) {
  return PpfReference{p, n, AlignNormalToX(n)};
}

namespace ppf_simd {

PairConstants MakePairConstants(const PpfReference& ref, const PpfQuantisation& q,
                                float spread_margin) {
  PairConstants c;
  c.px = ref.p.x(), c.py = ref.p.y(), c.pz = ref.p.z();
  c.nx = ref.n.x(), c.ny = ref.n.y(), c.nz = ref.n.z();
  c.b1x = ref.R_gS(1, 0), c.b1y = ref.R_gS(1, 1), c.b1z = ref.R_gS(1, 2);
  c.b2x = ref.R_gS(2, 0), c.b2y = ref.R_gS(2, 1), c.b2z = ref.R_gS(2, 2);
  c.inv_distance_step = 1.0f / q.distance_step;
  c.angle_scale = static_cast<float>(q.num_angle_bins) / 3.14159265358979f;
  c.max_distance_bins = static_cast<float>(q.num_distance_bins);
  c.spread_margin = spread_margin;
  c.num_distance_bins = q.num_distance_bins;
  c.num_angle_bins = q.num_angle_bins;
  c.last_angle_bin = q.num_angle_bins - 1;
  return c;
}

}  // namespace ppf_simd

PpfPairFeature ComputePairFeature(const PpfReference& ref, const Eigen::Vector3f& p_t,
                                  const Eigen::Vector3f& n_t, const PpfQuantisation& q,
                                  float spread_margin) {
  const ppf_simd::PairConstants c = ppf_simd::MakePairConstants(ref, q, spread_margin);
  PpfPairFeature f;
  ppf_simd::PairCoreT<true>(c, p_t.x(), p_t.y(), p_t.z(), n_t.x(), n_t.y(), n_t.z(), &f.key, &f.phi,
                            &f.neighbour_key);
  return f;
}

void ComputePairFeatures(const PpfReference& ref, const float* x, const float* y, const float* z,
                         const float* nx, const float* ny, const float* nz, int count,
                         const PpfQuantisation& q, std::uint32_t* keys, std::uint16_t* phis,
                         PpfSimdLevel simd, std::uint32_t* neighbour_keys, float spread_margin) {
  const ppf_simd::VoteKernels& kernels = ppf_simd::VoteKernelsFor(simd);
  const ppf_simd::PairConstants c = ppf_simd::MakePairConstants(ref, q, spread_margin);
  if (neighbour_keys) {
    kernels.spread_pair_features(c, x, y, z, nx, ny, nz, count, keys, phis, neighbour_keys);
  } else {
    kernels.pair_features(c, x, y, z, nx, ny, nz, count, keys, phis);
  }
}

}  // namespace kg
