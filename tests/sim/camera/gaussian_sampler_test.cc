#include "sim/camera/gaussian_sampler.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace kg {
namespace {

double NormalCdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

TEST(GaussianSamplerTest, InverseCdfMatchesKnownQuantiles) {
  EXPECT_NEAR(GaussianSampler::InverseCdf(0.5), 0.0, 1e-12);
  EXPECT_NEAR(GaussianSampler::InverseCdf(0.975), 1.959963984540054, 1e-10);
  EXPECT_NEAR(GaussianSampler::InverseCdf(0.841344746068543), 1.0, 1e-10);
  EXPECT_NEAR(GaussianSampler::InverseCdf(1e-10), -6.361340902404056, 1e-8);
  for (double p : {1e-300, 1e-20, 1e-5, 0.01, 0.2, 0.31, 0.49, 0.7, 0.999999}) {
    const double x = GaussianSampler::InverseCdf(p);
    EXPECT_NEAR(NormalCdf(x) / p, 1.0, 1e-9) << p;
  }
}

TEST(GaussianSamplerTest, SamplesAreStandardNormal) {
  const GaussianSampler sampler;
  std::mt19937_64 bits(3);
  const int n = 1000000;
  std::vector<double> x(n);
  double sum = 0, sum2 = 0;
  int beyond3 = 0;
  for (int i = 0; i < n; ++i) {
    x[i] = sampler.FromBits(bits());
    ASSERT_TRUE(std::isfinite(x[i]));
    sum += x[i];
    sum2 += x[i] * x[i];
    beyond3 += std::abs(x[i]) > 3;
  }
  EXPECT_NEAR(sum / n, 0, 0.005);
  EXPECT_NEAR(sum2 / n, 1, 0.005);
  EXPECT_NEAR(beyond3 / double(n), 2 * NormalCdf(-3), 0.0003);
  // Kolmogorov-Smirnov distance against Phi; the 1% critical value is 1.63 / sqrt(n).
  std::sort(x.begin(), x.end());
  double ks = 0;
  for (int i = 0; i < n; i += 97) ks = std::max(ks, std::abs(NormalCdf(x[i]) - (i + 0.5) / n));
  EXPECT_LT(ks, 1.63 / std::sqrt(double(n)));
}

TEST(GaussianSamplerTest, ExtremeBitsStayFinite) {
  const GaussianSampler sampler;
  EXPECT_LT(sampler.FromBits(0), -8.0f);
  EXPECT_GT(sampler.FromBits(~0ull), 8.0f);
  EXPECT_TRUE(std::isfinite(sampler.FromBits(0)));
  EXPECT_TRUE(std::isfinite(sampler.FromBits(~0ull)));
}

}  // namespace
}  // namespace kg
