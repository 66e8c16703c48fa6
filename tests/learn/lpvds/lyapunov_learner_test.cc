// The Lyapunov matrix step of LPV-DS: the analytic gradient against finite
// differences, a P found for demonstrations of a non-normal linear system
// whose |x| grows at first (P = I is violated, the learned P is not), P
// left at the identity when the demonstrations already descend |x|, and bad
// input.

#include "learn/lpvds/lyapunov_learner.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "runtime/common/error.h"

namespace kg {
namespace {

// Samples of xdot = A x along trajectories from `starts` points on the unit
// sphere (Euler, dt 0.01 s, 300 steps each).
void LinearSamples(const Eigen::MatrixXd& A, int starts, std::uint64_t seed, Eigen::MatrixXd* X,
                   Eigen::MatrixXd* V) {
  const int D = static_cast<int>(A.rows());
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  const int steps = 300;
  X->resize(D, starts * steps);
  V->resize(D, starts * steps);
  for (int s = 0; s < starts; ++s) {
    Eigen::VectorXd x(D);
    for (int i = 0; i < D; ++i) x(i) = normal(rng);
    x.normalize();
    for (int n = 0; n < steps; ++n) {
      X->col(s * steps + n) = x;
      V->col(s * steps + n) = A * x;
      x += 0.01 * A * x;
    }
  }
}

double AscendingFraction(const Eigen::MatrixXd& X, const Eigen::MatrixXd& V,
                         const Eigen::MatrixXd& P) {
  int n = 0;
  for (int i = 0; i < X.cols(); ++i) n += X.col(i).dot(P * V.col(i)) > 0;
  return static_cast<double>(n) / static_cast<double>(X.cols());
}

TEST(LyapunovLearnerTest, AnalyticGradientMatchesFiniteDifferences) {
  for (int D : {1, 2, 3, 5}) {
    Eigen::MatrixXd A = -Eigen::MatrixXd::Identity(D, D);
    if (D > 1) A(0, 1) = 5;
    Eigen::MatrixXd X, V;
    LinearSamples(A, 4, 3 + D, &X, &V);
    LyapunovOptions o;
    o.reward_weight = 0.01;  // both branches of the cost contribute
    std::mt19937_64 rng(D);
    std::normal_distribution<double> normal;
    std::vector<double> theta(D * (D + 1) / 2);
    for (double& t : theta) t = 0.4 * normal(rng);
    std::vector<double> grad(theta.size());
    const double J = LyapunovCost(X, V, o, theta.data(), grad.data());
    ASSERT_TRUE(std::isfinite(J));
    for (size_t i = 0; i < theta.size(); ++i) {
      const double h = 1e-6;
      std::vector<double> tp = theta, tm = theta;
      tp[i] += h;
      tm[i] -= h;
      const double fd =
          (LyapunovCost(X, V, o, tp.data(), nullptr) - LyapunovCost(X, V, o, tm.data(), nullptr)) /
          (2 * h);
      EXPECT_NEAR(grad[i], fd, 1e-6 * std::max(1.0, std::abs(fd))) << "D " << D << ", " << i;
    }
  }
}

TEST(LyapunovLearnerTest, FindsAQuadraticThatNonNormalDemonstrationsDescend) {
  Eigen::Matrix2d A;
  A << -1, 6, 0, -1;  // Hurwitz; A + A^T has the eigenvalue 4
  Eigen::MatrixXd X, V;
  LinearSamples(A, 8, 11, &X, &V);
  const LyapunovResult r = LearnLyapunovMatrix(X, V, LyapunovOptions());
  EXPECT_GT(r.ascending_identity, 0.05);
  EXPECT_GT(AscendingFraction(X, V, Eigen::Matrix2d::Identity()), 0.05);
  EXPECT_LT(r.ascending, 0.01);
  EXPECT_LT(AscendingFraction(X, V, r.P), 0.01);
  EXPECT_LT(r.cost, r.cost_identity);
  const Eigen::Vector2d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(r.P).eigenvalues();
  EXPECT_NEAR(ev(1), 1.0, 1e-12);
  EXPECT_GT(ev(0), 0);
  EXPECT_NEAR((r.P - r.P.transpose()).norm(), 0, 1e-15);
}

TEST(LyapunovLearnerTest, StaysAtTheIdentityWhenTheDemonstrationsDescendTheDistance) {
  Eigen::Matrix3d A;
  A << -1, 0.5, 0, -0.5, -1, 0, 0, 0, -2;  // A + A^T < 0
  Eigen::MatrixXd X, V;
  LinearSamples(A, 6, 5, &X, &V);
  const LyapunovResult r = LearnLyapunovMatrix(X, V, LyapunovOptions());
  EXPECT_EQ(r.ascending_identity, 0);
  EXPECT_TRUE(r.P.isApprox(Eigen::Matrix3d::Identity(), 1e-9)) << r.P;
}

TEST(LyapunovLearnerTest, RejectsBadInput) {
  Eigen::MatrixXd X = Eigen::MatrixXd::Random(2, 20), V = -X;
  LyapunovOptions o;
  EXPECT_NO_THROW(LearnLyapunovMatrix(X, V, o));
  EXPECT_THROW(LearnLyapunovMatrix(X, Eigen::MatrixXd::Zero(2, 19), o), ArgumentError);
  Eigen::MatrixXd bad = X;
  bad(1, 3) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(LearnLyapunovMatrix(bad, V, o), ArgumentError);
  EXPECT_THROW(LearnLyapunovMatrix(X, Eigen::MatrixXd::Zero(2, 20), o), ArgumentError);
  o.min_eigenvalue_fraction = 0;
  EXPECT_THROW(LearnLyapunovMatrix(X, V, o), ArgumentError);
}

}  // namespace
}  // namespace kg
