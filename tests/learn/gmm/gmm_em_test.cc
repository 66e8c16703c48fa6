// EM for Gaussian mixtures: recovers a known mixture, is deterministic for a
// seed, picks the true K by BIC, survives far-apart clusters (log domain),
// and applies a constrained M-step.

#include "learn/gmm/gmm_em.h"

#include <gtest/gtest.h>

#include <random>

#include "runtime/common/error.h"

namespace kg {
namespace {

Eigen::MatrixXd Sample(const std::vector<Eigen::Vector2d>& means, const std::vector<double>& sd,
                       int per_cluster, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n;
  Eigen::MatrixXd X(2, per_cluster * static_cast<int>(means.size()));
  for (size_t k = 0; k < means.size(); ++k) {
    for (int i = 0; i < per_cluster; ++i) {
      X.col(static_cast<int>(k) * per_cluster + i) =
          means[k] + sd[k] * Eigen::Vector2d(n(rng), n(rng));
    }
  }
  return X;
}

TEST(GmmEmTest, RecoversAKnownMixture) {
  const std::vector<Eigen::Vector2d> mu = {{0, 0}, {10, 0}, {0, 12}};
  const Eigen::MatrixXd X = Sample(mu, {1.0, 0.5, 2.0}, 400, 11);
  EmOptions o;
  o.num_components = 3;
  const EmResult r = FitGmmEm(X, o);
  ASSERT_EQ(r.gmm.num_components(), 3);
  EXPECT_TRUE(r.converged);
  std::string error;
  EXPECT_TRUE(IsValid(r.gmm, &error)) << error;
  for (const auto& m : mu) {
    double best = 1e9;
    int k_best = 0;
    for (int k = 0; k < 3; ++k) {
      const double d = (r.gmm.means.col(k) - m).norm();
      if (d < best) {
        best = d;
        k_best = k;
      }
    }
    EXPECT_LT(best, 0.3);
    EXPECT_NEAR(r.gmm.priors(k_best), 1.0 / 3, 0.02);
  }
  EXPECT_EQ(r.num_parameters, 2 + 6 + 9);
}

TEST(GmmEmTest, IsDeterministicForASeed) {
  const Eigen::MatrixXd X = Sample({{0, 0}, {5, 5}}, {1.0, 1.0}, 200, 3);
  EmOptions o;
  o.num_components = 4;
  o.seed = 42;
  const EmResult a = FitGmmEm(X, o);
  const EmResult b = FitGmmEm(X, o);
  EXPECT_EQ(a.gmm.means, b.gmm.means);
  EXPECT_EQ(a.log_likelihood, b.log_likelihood);
}

TEST(GmmEmTest, BicPicksTheTrueNumberOfClusters) {
  const Eigen::MatrixXd X = Sample({{0, 0}, {8, 0}, {0, 8}}, {1.0, 1.0, 1.0}, 300, 5);
  const BicSelection sel = SelectGmmByBic(X, 1, 6, EmOptions());
  EXPECT_EQ(sel.best.gmm.num_components(), 3);
  EXPECT_EQ(sel.k_values.size(), 6u);
}

TEST(GmmEmTest, FarApartClustersDoNotUnderflow) {
  const Eigen::MatrixXd X = Sample({{0, 0}, {1e6, -1e6}}, {1e-3, 1e-3}, 100, 9);
  EmOptions o;
  o.num_components = 2;
  const EmResult r = FitGmmEm(X, o);
  EXPECT_TRUE(std::isfinite(r.log_likelihood));
  EXPECT_NEAR(r.gmm.priors(0), 0.5, 1e-6);
}

TEST(GmmEmTest, AppliesTheConstrainedMStep) {
  const Eigen::MatrixXd X = Sample({{0, 0}, {6, 6}}, {1.0, 1.0}, 200, 4);
  EmOptions o;
  o.num_components = 2;
  int calls = 0;
  o.constrain = [&](GaussianMixture& g, const Eigen::VectorXd& counts) {
    ++calls;
    EXPECT_NEAR(counts.sum(), 400.0, 1e-6);
    g.means.row(1).setConstant(3.0);  // pin every mean's y to 3
  };
  const EmResult r = FitGmmEm(X, o);
  EXPECT_GT(calls, 1);
  EXPECT_NEAR(r.gmm.means(1, 0), 3.0, 1e-9);
  EXPECT_NEAR(r.gmm.means(1, 1), 3.0, 1e-9);
}

TEST(GmmEmTest, RejectsBadArguments) {
  EmOptions o;
  o.num_components = 0;
  EXPECT_THROW(FitGmmEm(Eigen::MatrixXd::Random(2, 50), o), ArgumentError);
  o.num_components = 2;
  EXPECT_THROW(FitGmmEm(Eigen::MatrixXd::Random(2, 2), o), ArgumentError);
}

}  // namespace
}  // namespace kg
