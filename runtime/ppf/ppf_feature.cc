#include "runtime/ppf/ppf_feature.h"

#include <sstream>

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

namespace {

// The reference surflet and the quantisation as plain floats, so the batch
// loop has no aliasing questions and vectorises.
struct PairConstants {
  float px, py, pz, nx, ny, nz;
  float b1x, b1y, b1z, b2x, b2y, b2z;
  float inv_distance_step, angle_scale, max_distance_bins;
  int num_distance_bins, num_angle_bins, last_angle_bin;
};

PairConstants MakeConstants(const PpfReference& ref, const PpfQuantisation& q) {
  PairConstants c;
  c.px = ref.p.x(), c.py = ref.p.y(), c.pz = ref.p.z();
  c.nx = ref.n.x(), c.ny = ref.n.y(), c.nz = ref.n.z();
  c.b1x = ref.R_gS(1, 0), c.b1y = ref.R_gS(1, 1), c.b1z = ref.R_gS(1, 2);
  c.b2x = ref.R_gS(2, 0), c.b2y = ref.R_gS(2, 1), c.b2z = ref.R_gS(2, 2);
  c.inv_distance_step = 1.0f / q.distance_step;
  c.angle_scale = static_cast<float>(q.num_angle_bins) / 3.14159265358979f;
  c.max_distance_bins = static_cast<float>(q.num_distance_bins);
  c.num_distance_bins = q.num_distance_bins;
  c.num_angle_bins = q.num_angle_bins;
  c.last_angle_bin = q.num_angle_bins - 1;
  return c;
}

inline int AngleBin(float cosine, const PairConstants& c) {
  const int bin = static_cast<int>(FastAcos(cosine) * c.angle_scale);
  return bin < c.last_angle_bin ? bin : c.last_angle_bin;
}

inline void PairCore(const PairConstants& c, float x, float y, float z, float tx, float ty, float tz,
                     std::uint32_t* key, std::uint16_t* phi) {
  const float dx = x - c.px, dy = y - c.py, dz = z - c.pz;
  const float dist = std::sqrt(dx * dx + dy * dy + dz * dz);
  const bool separated = dist > 1e-9f;
  const float inv = 1.0f / (separated ? dist : 1.0f);
  const float c1 = (c.nx * dx + c.ny * dy + c.nz * dz) * inv;
  const float c2 = (tx * dx + ty * dy + tz * dz) * inv;
  const float c3 = c.nx * tx + c.ny * ty + c.nz * tz;
  const int a1 = AngleBin(c1, c), a2 = AngleBin(c2, c), a3 = AngleBin(c3, c);
  float fd = dist * c.inv_distance_step;
  fd = fd < c.max_distance_bins ? fd : c.max_distance_bins;
  const int db = static_cast<int>(fd);
  const bool ok = separated && db < c.num_distance_bins;
  const int na = c.num_angle_bins;
  const std::uint32_t k = static_cast<std::uint32_t>(((db * na + a1) * na + a2) * na + a3);
  *key = ok ? k : kInvalidPpfKey;
  const float gy = c.b1x * dx + c.b1y * dy + c.b1z * dz;
  const float gz = c.b2x * dx + c.b2y * dy + c.b2z * dz;
  *phi = QuantisePhi(FastAtan2(gz, gy));
}

}  // namespace

PpfPairFeature ComputePairFeature(const PpfReference& ref, const Eigen::Vector3f& p_t, const Eigen::Vector3f& n_t,
                                  const PpfQuantisation& q) {
  const PairConstants c = MakeConstants(ref, q);
  PpfPairFeature f;
  PairCore(c, p_t.x(), p_t.y(), p_t.z(), n_t.x(), n_t.y(), n_t.z(), &f.key, &f.phi);
  return f;
}

// Cloned for AVX2 (8 pairs per instruction instead of SSE2's 4) and picked
// at load time by the CPU. AVX2 without FMA: no contraction, so every clone
// computes the same bits as ComputePairFeature.
__attribute__((target_clones("avx2", "default"))) void ComputePairFeatures(const PpfReference& ref,
                                                                           const float* __restrict x, const float* __restrict y,
                         const float* __restrict z, const float* __restrict nx, const float* __restrict ny,
                         const float* __restrict nz, int count, const PpfQuantisation& q,
                         std::uint32_t* __restrict keys, std::uint16_t* __restrict phis) {
  const PairConstants c = MakeConstants(ref, q);
  for (int i = 0; i < count; ++i) PairCore(c, x[i], y[i], z[i], nx[i], ny[i], nz[i], keys + i, phis + i);
}

}  // namespace kg
