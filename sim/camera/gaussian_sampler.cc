#include "sim/camera/gaussian_sampler.h"

#include <cmath>

namespace kg {
namespace {

constexpr double kSqrt2 = 1.4142135623730951;
constexpr double kInvSqrt2Pi = 0.3989422804014327;

double NormalCdf(double x) { return 0.5 * std::erfc(-x / kSqrt2); }

}  // namespace

double GaussianSampler::InverseCdf(double p) {
  if (p > 0.5) return -InverseCdf(1.0 - p);
  // Lower half: start from the tail asymptote, then Newton steps on Phi(x) - p.
  double x = p < 0.3 ? -std::sqrt(-2.0 * std::log(p)) + 1.0 : 0.0;
  for (int i = 0; i < 60; ++i) {
    const double density = kInvSqrt2Pi * std::exp(-0.5 * x * x);
    const double step = (NormalCdf(x) - p) / density;
    x -= step;
    if (std::abs(step) < 1e-13 * (1.0 + std::abs(x))) break;
  }
  return x;
}

GaussianSampler::GaussianSampler() : quantiles_(kCells + 1, 0.0f) {
  for (int i = 1; i < kCells; ++i) {
    quantiles_[i] = static_cast<float>(InverseCdf(static_cast<double>(i) / kCells));
  }
}

float GaussianSampler::FromBits(std::uint64_t bits) const {
  const int cell = static_cast<int>(bits >> (64 - kCellBits));
  // The remaining 52 bits place p inside the cell, strictly between its ends.
  const double frac = (static_cast<double>(bits & ((1ull << 52) - 1)) + 0.5) * 0x1p-52;
  if (cell == 0) return static_cast<float>(InverseCdf(frac / kCells));
  if (cell == kCells - 1) return static_cast<float>(-InverseCdf((1.0 - frac) / kCells));
  const float lo = quantiles_[cell], hi = quantiles_[cell + 1];
  return lo + static_cast<float>(frac) * (hi - lo);
}

}  // namespace kg
