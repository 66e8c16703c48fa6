// The SEDS objectives' analytic gradients against central finite
// differences, and the parametrisation's stability by construction.

#include "learn/seds/seds_objective.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <random>
#include <string>

#include "learn/seds/seds_parameters.h"
#include "runtime/dynamics/seds_model.h"

namespace kg {
namespace {

struct Case {
  int dim;
  int components;
  SedsObjective objective;
  bool optimize_gating;
  bool lyapunov = false;  // a random P (LPV-DS: A_k = P^-1 S_k) instead of P = I
  bool weighted = false;  // random MSE point weights instead of 1
};

std::string CaseName(const ::testing::TestParamInfo<Case>& info) {
  const Case& c = info.param;
  return "D" + std::to_string(c.dim) + "K" + std::to_string(c.components) +
         (c.objective == SedsObjective::kMse ? "Mse" : "Likelihood") +
         (c.optimize_gating ? "FreeGating" : "FixedGating") + (c.lyapunov ? "WithP" : "") +
         (c.weighted ? "Weighted" : "");
}

class SedsGradientTest : public ::testing::TestWithParam<Case> {};

TEST_P(SedsGradientTest, AnalyticGradientMatchesFiniteDifferences) {
  const Case c = GetParam();
  std::mt19937_64 rng(7 + c.dim * 10 + c.components);
  std::normal_distribution<double> normal;
  const int N = 40;
  Eigen::MatrixXd X(c.dim, N), V(c.dim, N);
  for (int n = 0; n < N; ++n) {
    for (int i = 0; i < c.dim; ++i) {
      X(i, n) = normal(rng);
      V(i, n) = -0.8 * X(i, n) + 0.3 * normal(rng);
    }
  }
  SedsLayout layout;
  layout.dim = c.dim;
  layout.num_components = c.components;
  layout.objective = c.objective;
  layout.optimize_gating = c.optimize_gating;
  SedsParameters gating;
  gating.means = Eigen::MatrixXd::Random(c.dim, c.components);
  for (int k = 0; k < c.components; ++k) {
    const Eigen::MatrixXd R = Eigen::MatrixXd::Random(c.dim, c.dim);
    gating.L.push_back(Eigen::MatrixXd(
        (R * R.transpose() + 0.5 * Eigen::MatrixXd::Identity(c.dim, c.dim)).llt().matrixL()));
  }
  Eigen::MatrixXd P;
  if (c.lyapunov) {
    const Eigen::MatrixXd R = Eigen::MatrixXd::Random(c.dim, c.dim);
    P = R * R.transpose() + 0.2 * Eigen::MatrixXd::Identity(c.dim, c.dim);
  }
  Eigen::VectorXd weights;
  if (c.weighted) weights = Eigen::VectorXd::Random(N).array().abs() * 3;
  SedsObjectiveFunction f(X, V, layout, 0.01, gating, P, weights);
  std::vector<double> theta(f.num_parameters());
  for (double& t : theta) t = 0.5 * normal(rng);
  std::vector<double> grad(theta.size());
  const double J = f.Evaluate(theta.data(), grad.data());
  ASSERT_TRUE(std::isfinite(J));
  EXPECT_DOUBLE_EQ(J, f.Evaluate(theta.data(), nullptr));
  double worst = 0;
  for (size_t i = 0; i < theta.size(); ++i) {
    const double h = 1e-6;
    std::vector<double> tp = theta, tm = theta;
    tp[i] += h;
    tm[i] -= h;
    const double fd = (f.Evaluate(tp.data(), nullptr) - f.Evaluate(tm.data(), nullptr)) / (2 * h);
    const double err = std::abs(fd - grad[i]) / std::max(1.0, std::abs(fd));
    worst = std::max(worst, err);
    EXPECT_LT(err, 1e-6) << "parameter " << i << ": analytic " << grad[i] << ", numeric " << fd;
  }
  EXPECT_LT(worst, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(
    DimsAndObjectives, SedsGradientTest,
    ::testing::Values(
        Case{1, 2, SedsObjective::kMse, true}, Case{2, 3, SedsObjective::kMse, true},
        Case{3, 3, SedsObjective::kMse, true}, Case{6, 2, SedsObjective::kMse, true},
        Case{2, 3, SedsObjective::kMse, false}, Case{4, 2, SedsObjective::kMse, false},
        Case{1, 2, SedsObjective::kLikelihood, true}, Case{2, 3, SedsObjective::kLikelihood, true},
        Case{3, 3, SedsObjective::kLikelihood, true}, Case{5, 2, SedsObjective::kLikelihood, true},
        Case{2, 3, SedsObjective::kLikelihood, false},
        Case{3, 2, SedsObjective::kLikelihood, false}, Case{2, 3, SedsObjective::kMse, false, true},
        Case{3, 2, SedsObjective::kMse, true, true},
        Case{3, 2, SedsObjective::kLikelihood, false, true},
        Case{3, 3, SedsObjective::kMse, false, false, true},
        Case{2, 2, SedsObjective::kMse, true, true, true}),
    CaseName);

TEST(SedsParametersTest, EveryParameterVectorIsStable) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> normal;
  const double eps = 0.05;
  for (int trial = 0; trial < 200; ++trial) {
    const int D = 1 + trial % 4;
    Eigen::MatrixXd B(D, D), C(D, D);
    for (int i = 0; i < D; ++i) {
      for (int j = 0; j < D; ++j) {
        B(i, j) = 3 * normal(rng);
        C(i, j) = 10 * normal(rng);
      }
    }
    const Eigen::MatrixXd A = StableMatrix(B, C, eps);
    EXPECT_LE(MaxEigenvalueOfSymmetricPart(A), -2 * eps * (1 - 1e-9));
  }
}

TEST(SedsParametersTest, PackUnpackRoundTrips) {
  for (SedsObjective o : {SedsObjective::kMse, SedsObjective::kLikelihood}) {
    const int D = 3, K = 2;
    SedsLayout layout;
    layout.dim = D;
    layout.num_components = K;
    layout.objective = o;
    std::vector<double> theta(layout.Size());
    for (size_t i = 0; i < theta.size(); ++i) theta[i] = 0.1 * static_cast<double>(i) - 1.0;
    const SedsParameters p = UnpackSedsParameters(theta.data(), layout, SedsParameters());
    std::vector<double> again(theta.size());
    PackSedsParameters(p, layout, again.data());
    for (size_t i = 0; i < theta.size(); ++i) EXPECT_NEAR(again[i], theta[i], 1e-12);
  }
}

TEST(SedsParametersTest, StableFactorsKeepStableMatricesAndProjectUnstableOnes) {
  Eigen::Matrix2d A_stable;
  A_stable << -2.0, 1.0, -0.5, -1.5;
  Eigen::MatrixXd B, C;
  StableFactors(A_stable, 0.01, 1e-9, &B, &C);
  EXPECT_TRUE(StableMatrix(B, C, 0.01).isApprox(A_stable, 1e-9));
  Eigen::Matrix2d A_unstable;
  A_unstable << 1.0, 3.0, 0.0, -1.0;
  StableFactors(A_unstable, 0.01, 0.05, &B, &C);
  const Eigen::MatrixXd P = StableMatrix(B, C, 0.01);
  EXPECT_LT(MaxEigenvalueOfSymmetricPart(P), -0.02);
  EXPECT_NEAR((P - P.transpose())(0, 1), (A_unstable - A_unstable.transpose())(0, 1), 1e-12);
}

}  // namespace
}  // namespace kg
