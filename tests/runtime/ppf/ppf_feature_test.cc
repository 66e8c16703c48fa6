#include "runtime/ppf/ppf_feature.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <vector>

#include "tests/testing/ppf_simd_levels.h"

namespace kg {
namespace {

PpfQuantisation DefaultQuantisation() {
  PpfQuantisation q;
  q.distance_step = 0.005f;
  q.num_distance_bins = 21;
  return q;
}

Eigen::Vector3f RandomUnit(std::mt19937& rng) {
  std::normal_distribution<float> g;
  return Eigen::Vector3f(g(rng), g(rng), g(rng)).normalized();
}

TEST(PpfFeature, FastAcosAndAtan2MatchTheLibrary) {
  for (int i = 0; i <= 20000; ++i) {
    const float x = -1.0f + 2.0f * i / 20000.0f;
    EXPECT_NEAR(FastAcos(x), std::acos(x), 2e-6f) << x;
  }
  EXPECT_FLOAT_EQ(FastAcos(1.5f), 0.0f);
  EXPECT_NEAR(FastAcos(-1.5f), M_PI, 1e-6);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-2.0f, 2.0f);
  for (int i = 0; i < 20000; ++i) {
    const float y = u(rng), x = u(rng);
    EXPECT_NEAR(FastAtan2(y, x), std::atan2(y, x), 2e-6f) << y << " " << x;
  }
}

TEST(PpfFeature, AlignNormalToXIsARotationTakingTheNormalToX) {
  std::mt19937 rng(5);
  for (int i = 0; i < 1000; ++i) {
    Eigen::Vector3f n = RandomUnit(rng);
    if (i == 0) n = -Eigen::Vector3f::UnitZ();
    if (i == 1) n = Eigen::Vector3f::UnitZ();
    const Eigen::Matrix3f R = AlignNormalToX(n);
    EXPECT_NEAR((R * R.transpose() - Eigen::Matrix3f::Identity()).norm(), 0.0f, 1e-5f);
    EXPECT_NEAR(R.determinant(), 1.0f, 1e-5f);
    EXPECT_NEAR((R * n - Eigen::Vector3f::UnitX()).norm(), 0.0f, 1e-5f);
  }
}

TEST(PpfFeature, KeyPartsAreTheDiscretisedFeature) {
  const PpfQuantisation q = DefaultQuantisation();
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-0.03f, 0.03f);  // |d| < 21 bins x 5 mm
  int checked = 0;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3f p1(u(rng), u(rng), u(rng)), p2(u(rng), u(rng), u(rng));
    const Eigen::Vector3f n1 = RandomUnit(rng), n2 = RandomUnit(rng);
    const PpfPairFeature f = ComputePairFeature(MakeReference(p1, n1), p2, n2, q);
    ASSERT_NE(f.key, kInvalidPpfKey);
    const Eigen::Vector3f d = p2 - p1;
    const double step = M_PI / q.num_angle_bins;
    const double a1 = std::acos(std::clamp<double>(n1.dot(d.normalized()), -1, 1));
    const double a2 = std::acos(std::clamp<double>(n2.dot(d.normalized()), -1, 1));
    const double a3 = std::acos(std::clamp<double>(n1.dot(n2), -1, 1));
    const PpfKeyParts k = SplitKey(f.key, q);
    // Away from bin edges the bins are exactly floor(angle / step).
    const auto away = [&](double a) { return std::abs(a / step - std::round(a / step)) > 1e-3; };
    if (!away(a1) || !away(a2) || !away(a3) ||
        std::abs(d.norm() / q.distance_step - std::round(d.norm() / q.distance_step)) < 1e-3)
      continue;
    ++checked;
    EXPECT_EQ(k.distance_bin, static_cast<int>(d.norm() / q.distance_step));
    EXPECT_EQ(k.angle_nd1, std::min(q.num_angle_bins - 1, static_cast<int>(a1 / step)));
    EXPECT_EQ(k.angle_nd2, std::min(q.num_angle_bins - 1, static_cast<int>(a2 / step)));
    EXPECT_EQ(k.angle_nn, std::min(q.num_angle_bins - 1, static_cast<int>(a3 / step)));
  }
  EXPECT_GT(checked, 1900);
}

TEST(PpfFeature, FarAndCoincidentPairsHaveNoKey) {
  const PpfQuantisation q = DefaultQuantisation();
  const Eigen::Vector3f n = Eigen::Vector3f::UnitZ();
  const PpfReference ref = MakeReference(Eigen::Vector3f::Zero(), n);
  EXPECT_EQ(ComputePairFeature(ref, Eigen::Vector3f::Zero(), n, q).key, kInvalidPpfKey);
  EXPECT_EQ(ComputePairFeature(ref, Eigen::Vector3f(0.2f, 0, 0), n, q).key, kInvalidPpfKey);
  EXPECT_NE(ComputePairFeature(ref, Eigen::Vector3f(0.1f, 0, 0), n, q).key, kInvalidPpfKey);
}

class PpfFeatureAtLevel : public testing::PpfSimdLevelTest<> {};

// At every level the batch equals ComputePairFeature bit for bit, and the
// scalar level's batch (planar angles of invalid pairs included): many
// references, batch lengths 0 .. 39 (about the vector widths) and longer
// ones, unaligned starts.
TEST_P(PpfFeatureAtLevel, BatchEqualsScalarBitForBit) {
  const PpfQuantisation q = DefaultQuantisation();
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-0.08f, 0.08f);
  const int n = 1003;
  std::vector<float> x(n), y(n), z(n), nx(n), ny(n), nz(n);
  for (int i = 0; i < n; ++i) {
    x[i] = u(rng), y[i] = u(rng), z[i] = u(rng);
    const Eigen::Vector3f m = RandomUnit(rng);
    nx[i] = m.x(), ny[i] = m.y(), nz[i] = m.z();
  }
  x[5] = y[5] = z[5] = 0.0f;  // coincides with the first reference
  std::vector<std::uint32_t> keys(n), scalar_keys(n), neighbours(n), scalar_neighbours(n);
  std::vector<std::uint16_t> phis(n), scalar_phis(n);
  const float margin = 0.3f;
  for (int trial = 0; trial < 80; ++trial) {
    const Eigen::Vector3f p =
        trial == 0 ? Eigen::Vector3f::Zero() : Eigen::Vector3f(u(rng), u(rng), u(rng));
    const PpfReference ref = MakeReference(p, RandomUnit(rng));
    const int begin = trial == 0 ? 0 : static_cast<int>(rng() % 16);
    const int count = trial == 0 ? n : (trial < 40 ? trial : static_cast<int>(rng() % (n - begin)));
    SCOPED_TRACE(::testing::Message()
                 << "trial " << trial << " begin " << begin << " count " << count);
    ComputePairFeatures(ref, &x[begin], &y[begin], &z[begin], &nx[begin], &ny[begin], &nz[begin],
                        count, q, keys.data(), phis.data(), GetParam());
    ComputePairFeatures(ref, &x[begin], &y[begin], &z[begin], &nx[begin], &ny[begin], &nz[begin],
                        count, q, scalar_keys.data(), scalar_phis.data(), PpfSimdLevel::kScalar);
    ComputePairFeatures(ref, &x[begin], &y[begin], &z[begin], &nx[begin], &ny[begin], &nz[begin],
                        count, q, scalar_keys.data(), scalar_phis.data(), GetParam(),
                        neighbours.data(), margin);
    ComputePairFeatures(ref, &x[begin], &y[begin], &z[begin], &nx[begin], &ny[begin], &nz[begin],
                        count, q, scalar_keys.data(), scalar_phis.data(), PpfSimdLevel::kScalar,
                        scalar_neighbours.data(), margin);
    for (int i = 0; i < count; ++i) {
      const int t = begin + i;
      const PpfPairFeature f = ComputePairFeature(ref, Eigen::Vector3f(x[t], y[t], z[t]),
                                                  Eigen::Vector3f(nx[t], ny[t], nz[t]), q);
      ASSERT_EQ(keys[i], f.key) << i;
      if (f.key != kInvalidPpfKey) {
        ASSERT_EQ(phis[i], f.phi) << i;
      }
      ASSERT_EQ(keys[i], scalar_keys[i]) << i;
      ASSERT_EQ(phis[i], scalar_phis[i]) << i;
      ASSERT_EQ(neighbours[i], ComputePairFeature(ref, Eigen::Vector3f(x[t], y[t], z[t]),
                                                  Eigen::Vector3f(nx[t], ny[t], nz[t]), q, margin)
                                   .neighbour_key)
          << i;
      ASSERT_EQ(neighbours[i], scalar_neighbours[i]) << i;
    }
    if (trial == 0) {
      EXPECT_EQ(keys[5], kInvalidPpfKey);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Levels, PpfFeatureAtLevel, testing::AllPpfSimdLevels(),
                         testing::PpfSimdLevelName);

// The neighbouring key differs from the key in the one component nearest
// to an edge of its bin, by one bin across that edge, exactly when that
// edge is within the margin; margin 0 gives none.
TEST(PpfFeature, NeighbourKeyCrossesTheNearestBinEdgeWithinTheMargin) {
  const PpfQuantisation q = DefaultQuantisation();
  std::mt19937 rng(17);
  std::uniform_real_distribution<float> u(-0.03f, 0.03f);
  const float margin = 0.25f;
  int spread = 0, tested = 0;
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Vector3f p1(u(rng), u(rng), u(rng)), p2(u(rng), u(rng), u(rng));
    const Eigen::Vector3f n1 = RandomUnit(rng), n2 = RandomUnit(rng);
    const PpfReference ref = MakeReference(p1, n1);
    EXPECT_EQ(ComputePairFeature(ref, p2, n2, q).neighbour_key, kInvalidPpfKey);
    const PpfPairFeature f = ComputePairFeature(ref, p2, n2, q, margin);
    ASSERT_NE(f.key, kInvalidPpfKey);
    // The components' values in bins, and their distance to an edge with a bin beyond.
    const Eigen::Vector3f d = p2 - p1;
    const double scale = q.num_angle_bins / M_PI;
    const double values[4] = {d.norm() / q.distance_step,
                              std::acos(std::clamp<double>(n1.dot(d.normalized()), -1, 1)) * scale,
                              std::acos(std::clamp<double>(n2.dot(d.normalized()), -1, 1)) * scale,
                              std::acos(std::clamp<double>(n1.dot(n2), -1, 1)) * scale};
    const int last[4] = {q.num_distance_bins - 1, q.num_angle_bins - 1, q.num_angle_bins - 1,
                         q.num_angle_bins - 1};
    double nearest = 2.0;
    int nearest_component = -1, across = 0;
    bool ambiguous = false;
    for (int k = 0; k < 4; ++k) {
      const int bin = std::min(last[k], static_cast<int>(values[k]));
      const double frac = values[k] - bin;
      for (const auto& [gap, step] : {std::pair<double, int>{bin > 0 ? frac : 2.0, -1},
                                      std::pair<double, int>{bin < last[k] ? 1 - frac : 2.0, 1}}) {
        if (std::abs(gap - nearest) < 1e-3 || std::abs(gap - margin) < 1e-3) ambiguous = true;
        if (gap < nearest) nearest = gap, nearest_component = k, across = step;
      }
    }
    if (ambiguous) continue;  // within the float rounding of a tie or of the margin
    ++tested;
    if (nearest >= margin) {
      EXPECT_EQ(f.neighbour_key, kInvalidPpfKey) << i;
      continue;
    }
    ++spread;
    ASSERT_NE(f.neighbour_key, kInvalidPpfKey) << i;
    const PpfKeyParts a = SplitKey(f.key, q), b = SplitKey(f.neighbour_key, q);
    const int delta[4] = {b.distance_bin - a.distance_bin, b.angle_nd1 - a.angle_nd1,
                          b.angle_nd2 - a.angle_nd2, b.angle_nn - a.angle_nn};
    for (int k = 0; k < 4; ++k) EXPECT_EQ(delta[k], k == nearest_component ? across : 0) << i;
  }
  EXPECT_GT(tested, 2800);
  EXPECT_GT(spread, tested / 2);  // four components, each within 0.25 of an edge half the time
}

// The feature is invariant under rigid motions, and the planar angles of the
// moved and the original pair give the rotation about x that aligns them.
TEST(PpfFeature, AlphaAlignsAMovedPair) {
  PpfQuantisation q = DefaultQuantisation();
  std::mt19937 rng(13);
  std::uniform_real_distribution<float> u(-0.04f, 0.04f);
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector3f p1(u(rng), u(rng), u(rng)), p2(u(rng), u(rng), u(rng));
    const Eigen::Vector3f n1 = RandomUnit(rng), n2 = RandomUnit(rng);
    const Eigen::Matrix3f R =
        Eigen::AngleAxisf(2.0f * u(rng) * 40.0f, RandomUnit(rng)).toRotationMatrix();
    const Eigen::Vector3f t(u(rng), u(rng), u(rng));
    const PpfReference a = MakeReference(p1, n1);
    const PpfReference b = MakeReference(R * p1 + t, R * n1);
    const PpfPairFeature fa = ComputePairFeature(a, p2, n2, q);
    const PpfPairFeature fb = ComputePairFeature(b, R * p2 + t, R * n2, q);
    const float alpha = PhiRadians(static_cast<std::uint16_t>(fb.phi - fa.phi));
    // X = T_b^-1 Rx(alpha) T_a must reproduce (R, t) on the pair.
    const Eigen::Matrix3f X =
        b.R_gS.transpose() * Eigen::AngleAxisf(alpha, Eigen::Vector3f::UnitX()) * a.R_gS;
    EXPECT_LT((X - R).norm(), 2e-3f);
  }
}

}  // namespace
}  // namespace kg
