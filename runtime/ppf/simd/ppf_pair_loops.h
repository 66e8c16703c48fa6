#pragma once
// The pair-feature loop the kernel variants share (and ComputePairFeature),
// compiled by every variant's source with that variant's flags (the
// compiler vectorises it for the target). Internal to kg::ppf.
//
// Everything here is always inlined: a function of this header compiled in
// an -mavx2 source must leave no out-of-line copy that the linker could
// pick for the baseline code.

#include <cmath>
#include <cstdint>

#include "runtime/ppf/ppf_feature.h"
#include "runtime/ppf/simd/ppf_vote_kernels.h"

namespace kg::ppf_simd {

__attribute__((always_inline)) inline int AngleBin(float value, const PairConstants& c) {
  const int bin = static_cast<int>(value);
  return bin < c.last_angle_bin ? bin : c.last_angle_bin;
}

// For a component of value `v` (in bins) in bin `b` of [0, last]: the
// distance to the nearer edge of the bin that has a bin beyond it (2 when
// neither has) and the step, -1 or +1, across that edge.
__attribute__((always_inline)) inline void NearestEdge(float v, int b, int last, float* gap,
                                                       int* step) {
  const float f = v - static_cast<float>(b);  // in [0, 1]; 1 only at a clamped last bin
  const float lo = b > 0 ? f : 2.0f;
  const float hi = b < last ? 1.0f - f : 2.0f;
  *gap = lo < hi ? lo : hi;
  *step = lo < hi ? -1 : 1;
}

// Key and planar angle of the pair (reference, target (x, y, z), (tx, ty, tz)),
// and with kSpread its neighbouring key (SpreadPairFeaturesFn).
template <bool kSpread>
__attribute__((always_inline)) inline void PairCoreT(const PairConstants& c, float x, float y,
                                                     float z, float tx, float ty, float tz,
                                                     std::uint32_t* key, std::uint16_t* phi,
                                                     std::uint32_t* neighbour) {
  const float dx = x - c.px, dy = y - c.py, dz = z - c.pz;
  const float dist = std::sqrt(dx * dx + dy * dy + dz * dz);
  const bool separated = dist > 1e-9f;
  const float inv = 1.0f / (separated ? dist : 1.0f);
  const float c1 = (c.nx * dx + c.ny * dy + c.nz * dz) * inv;
  const float c2 = (tx * dx + ty * dy + tz * dz) * inv;
  const float c3 = c.nx * tx + c.ny * ty + c.nz * tz;
  const float v1 = FastAcos(c1) * c.angle_scale, v2 = FastAcos(c2) * c.angle_scale,
              v3 = FastAcos(c3) * c.angle_scale;
  const int a1 = AngleBin(v1, c), a2 = AngleBin(v2, c), a3 = AngleBin(v3, c);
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
  if constexpr (kSpread) {
    float gap, g;
    int step, s;
    NearestEdge(fd, db, c.num_distance_bins - 1, &gap, &step);
    int delta = step * na * na * na;
    NearestEdge(v1, a1, c.last_angle_bin, &g, &s);
    delta = g < gap ? s * na * na : delta;
    gap = g < gap ? g : gap;
    NearestEdge(v2, a2, c.last_angle_bin, &g, &s);
    delta = g < gap ? s * na : delta;
    gap = g < gap ? g : gap;
    NearestEdge(v3, a3, c.last_angle_bin, &g, &s);
    delta = g < gap ? s : delta;
    gap = g < gap ? g : gap;
    *neighbour =
        ok && gap < c.spread_margin ? static_cast<std::uint32_t>(k + delta) : kInvalidPpfKey;
  }
}

__attribute__((always_inline)) inline void PairCore(const PairConstants& c, float x, float y,
                                                    float z, float tx, float ty, float tz,
                                                    std::uint32_t* key, std::uint16_t* phi) {
  PairCoreT<false>(c, x, y, z, tx, ty, tz, key, phi, nullptr);
}

// PairFeaturesFn. Vectorises (no FMA in any variant's flags: no
// contraction, so every variant computes the bits of ComputePairFeature).
__attribute__((always_inline)) inline void PairFeaturesLoop(
    const PairConstants& c, const float* __restrict x, const float* __restrict y,
    const float* __restrict z, const float* __restrict nx, const float* __restrict ny,
    const float* __restrict nz, int count, std::uint32_t* __restrict keys,
    std::uint16_t* __restrict phis) {
  for (int i = 0; i < count; ++i) {
    PairCore(c, x[i], y[i], z[i], nx[i], ny[i], nz[i], keys + i, phis + i);
  }
}

// SpreadPairFeaturesFn (the same about vectorisation and bits).
__attribute__((always_inline)) inline void SpreadPairFeaturesLoop(
    const PairConstants& c, const float* __restrict x, const float* __restrict y,
    const float* __restrict z, const float* __restrict nx, const float* __restrict ny,
    const float* __restrict nz, int count, std::uint32_t* __restrict keys,
    std::uint16_t* __restrict phis, std::uint32_t* __restrict neighbours) {
  for (int i = 0; i < count; ++i) {
    PairCoreT<true>(c, x[i], y[i], z[i], nx[i], ny[i], nz[i], keys + i, phis + i, neighbours + i);
  }
}

}  // namespace kg::ppf_simd
