#pragma once
// Fast standard normal samples by inverting the normal CDF through a table:
// a uniform p in (0, 1) is mapped to Phi^-1(p) by linear interpolation between
// 4096 equally spaced quantiles, and exactly (Newton on erfc) in the two
// outer cells. About 3 ns per sample against about 16 ns for
// std::normal_distribution; the camera draws three per pixel.

#include <cstdint>
#include <vector>

namespace kg {

class GaussianSampler {
 public:
  GaussianSampler();

  // One N(0, 1) sample from 64 random bits (e.g. a generator's output).
  float FromBits(std::uint64_t bits) const;
  // Phi^-1(p) for p in (0, 1), to about 1e-12 (the slow exact path).
  static double InverseCdf(double p);

 private:
  static constexpr int kCellBits = 12;
  static constexpr int kCells = 1 << kCellBits;
  std::vector<float> quantiles_;  // (kCells + 1) Phi^-1(i / kCells); the ends are unused
};

}  // namespace kg
