#pragma once
// Point pair features (Drost et al. 2010) and their discretisation, in float.
//
// For two surflets (p_r, n_r) and (p_t, n_t) the feature is
//   F = (|d|, angle(n_r, d), angle(n_t, d), angle(n_r, n_t)),  d = p_t - p_r.
// It is discretised into one integer key
//   key = ((dist_bin * A + a1) * A + a2) * A + a3,  A = num_angle_bins.
// Each surflet also has a local frame g: R_gS maps n_r onto +x, and the
// planar angle phi of a pair is the polar angle of R_gS (p_t - p_r) in the
// g frame's (y, z) plane. Two pairs with the same key are aligned by a
// rotation about x by alpha = phi_scene - phi_model. Angles phi are stored
// quantised to 1/65536 of a turn so that differences wrap for free.
//
// The model builder and the matcher share these functions, so a model pair
// and a scene pair that describe the same geometry get bit-identical keys.

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <string>

#include "runtime/ppf/ppf_simd.h"

namespace kg {

inline constexpr std::uint32_t kInvalidPpfKey = 0xFFFFFFFFu;
inline constexpr float kTwoPi = 6.28318530717958647692f;
// Quantised planar angle: 65536 units per turn.
inline constexpr float kPhiUnitsPerRadian = 65536.0f / kTwoPi;

// How features are discretised. Derived from the model diameter by the
// builder and stored in the model.
struct PpfQuantisation {
  float distance_step = 0.0f;  // metres per distance bin (builder default: 0.05 x diameter)
  int num_distance_bins = 0;   // distances in [0, num_distance_bins * distance_step) are kept
  int num_angle_bins = 30;     // bins over [0, pi] for each of the three feature angles
  int num_alpha_bins = 30;     // bins over one turn for the rotation about the g-frame x axis

  // Number of distinct keys: num_distance_bins * num_angle_bins^3.
  std::uint64_t key_space() const {
    const std::uint64_t a = static_cast<std::uint64_t>(num_angle_bins);
    return static_cast<std::uint64_t>(num_distance_bins) * a * a * a;
  }
  // True when every field is in range and key_space() < 2^31.
  bool IsValid(std::string* error) const;
};

// The four discrete feature components of a key.
struct PpfKeyParts {
  int distance_bin;
  int angle_nd1;  // angle(n_r, d) bin
  int angle_nd2;  // angle(n_t, d) bin
  int angle_nn;   // angle(n_r, n_t) bin
};
PpfKeyParts SplitKey(std::uint32_t key, const PpfQuantisation& q);

// acos on [-1, 1] (inputs clamped), max error about 2e-7 rad
// (Abramowitz & Stegun 4.4.46). Branch-free so loops over it vectorise.
inline float FastAcos(float x) {
  x = x > 1.0f ? 1.0f : (x < -1.0f ? -1.0f : x);
  const float ax = std::fabs(x);
  float p = -0.0012624911f;
  p = p * ax + 0.0066700901f;
  p = p * ax - 0.0170881256f;
  p = p * ax + 0.0308918810f;
  p = p * ax - 0.0501743046f;
  p = p * ax + 0.0889789874f;
  p = p * ax - 0.2145988016f;
  p = p * ax + 1.5707963050f;
  const float r = std::sqrt(1.0f - ax) * p;
  return x < 0.0f ? 3.14159265358979f - r : r;
}

// atan2(y, x) in [-pi, pi], max error about 1e-6 rad (Abramowitz & Stegun
// 4.4.49 on [0, 1] with octant reduction). Branch-free.
inline float FastAtan2(float y, float x) {
  const float ax = std::fabs(x), ay = std::fabs(y);
  const float mx = ax > ay ? ax : ay;
  const float mn = ax > ay ? ay : ax;
  const float a = mn / (mx > 0.0f ? mx : 1.0f);
  const float s = a * a;
  float p = 0.0028662257f;
  p = p * s - 0.0161657367f;
  p = p * s + 0.0429096138f;
  p = p * s - 0.0752896400f;
  p = p * s + 0.1065626393f;
  p = p * s - 0.1420889944f;
  p = p * s + 0.1999355085f;
  p = p * s - 0.3333314528f;
  float r = a + a * s * p;
  r = ay > ax ? 1.57079637f - r : r;
  r = x < 0.0f ? 3.14159274f - r : r;
  return y < 0.0f ? -r : r;
}

// Quantised planar angle of `phi` radians in [-pi, pi]: round(phi * 65536 / 2 pi) mod 65536.
inline std::uint16_t QuantisePhi(float phi) {
  return static_cast<std::uint16_t>(static_cast<std::int32_t>(phi * kPhiUnitsPerRadian + 65536.5f) &
                                    0xFFFF);
}
// Radians of a quantised angle, in [0, 2 pi).
inline float PhiRadians(std::uint16_t phi) { return static_cast<float>(phi) / kPhiUnitsPerRadian; }

// The rotation R_gS of a surflet's local frame: rows (n, b1, b2), an
// orthonormal right-handed basis with n first, so R_gS * n = +x. `n` unit.
// (Duff et al. 2017, branch-free and continuous except at n_z = 0 sign flips,
// which is harmless: any completion gives the same poses.)
Eigen::Matrix3f AlignNormalToX(const Eigen::Vector3f& n);

// Everything the batch feature loop needs about one reference surflet.
struct PpfReference {
  Eigen::Vector3f p;     // point, metres, frame of the cloud
  Eigen::Vector3f n;     // unit normal
  Eigen::Matrix3f R_gS;  // AlignNormalToX(n)
};
PpfReference MakeReference(const Eigen::Vector3f& p, const Eigen::Vector3f& n);

// Key and quantised planar angle of the pair (ref, (p_t, n_t)). The key is
// kInvalidPpfKey when |d| is below 1e-9 m or beyond the last distance bin.
// The neighbouring key (after Vidal et al. 2018, for scene pairs whose noise
// moved a component across a bin edge): of the four components, the one
// nearest to an edge of its bin moved across it, when that edge is within
// `spread_margin` bins (in [0, 0.5]) and a bin lies beyond; otherwise (and
// always at margin 0) kInvalidPpfKey.
struct PpfPairFeature {
  std::uint32_t key;
  std::uint16_t phi;
  std::uint32_t neighbour_key;
};
PpfPairFeature ComputePairFeature(const PpfReference& ref, const Eigen::Vector3f& p_t,
                                  const Eigen::Vector3f& n_t, const PpfQuantisation& q,
                                  float spread_margin = 0.0f);

// The same for `count` targets stored as structure-of-arrays (x, y, z,
// nx, ny, nz: each `count` floats). Writes keys[i] and phis[i], and
// neighbour_keys[i] unless it is null. The loop vectorises; `simd` picks
// the variant (ppf_simd.h), and every variant's results equal
// ComputePairFeature bit for bit. Throws kg::ArgumentError for a level this
// CPU does not run.
void ComputePairFeatures(const PpfReference& ref, const float* x, const float* y, const float* z,
                         const float* nx, const float* ny, const float* nz, int count,
                         const PpfQuantisation& q, std::uint32_t* keys, std::uint16_t* phis,
                         PpfSimdLevel simd = PpfSimdLevel::kAuto,
                         std::uint32_t* neighbour_keys = nullptr, float spread_margin = 0.0f);

}  // namespace kg
