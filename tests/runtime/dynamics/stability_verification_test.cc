// The stability verification passes a stable model and flags each kind of
// failure: a non-negative-definite symmetric part, f(x*) != 0 through a
// wrong target, and non-converging rollouts. VerifyCds verifies both parts
// of a CDS model and names the one that fails.

#include "runtime/dynamics/stability_verification.h"

#include <gtest/gtest.h>

#include "runtime/common/error.h"

namespace kg {
namespace {

SedsModel TwoComponentModel() {
  SedsModel m;
  m.gating.priors = Eigen::Vector2d(0.4, 0.6);
  m.gating.means.resize(2, 2);
  m.gating.means << -5, 5, 2, -2;
  m.gating.covariances = {Eigen::Matrix2d::Identity() * 9, Eigen::Matrix2d::Identity() * 4};
  Eigen::Matrix2d A1, A2;
  A1 << -1.0, 2.0, -2.0, -1.0;
  A2 << -0.5, 0.0, 0.0, -2.0;
  m.A = {A1, A2};
  m.target = Eigen::Vector2d::Zero();
  m.margin = 0.2;
  m.data_min = Eigen::Vector2d(-10, -6);
  m.data_max = Eigen::Vector2d(10, 6);
  m.demo_starts.resize(2, 2);
  m.demo_starts << -10, 10, 6, -6;
  return m;
}

// A 1-D SEDS with one component, xdot = -rate x, data in [-0.2, 0].
SedsModel OneDimensionalModel(double rate) {
  SedsModel m;
  m.gating.priors = Eigen::VectorXd::Ones(1);
  m.gating.means = Eigen::MatrixXd::Constant(1, 1, -0.1);
  m.gating.covariances = {Eigen::MatrixXd::Constant(1, 1, 0.01)};
  m.A = {Eigen::MatrixXd::Constant(1, 1, -rate)};
  m.target = Eigen::VectorXd::Zero(1);
  m.margin = 0.1;
  m.data_min = Eigen::VectorXd::Constant(1, -0.2);
  m.data_max = Eigen::VectorXd::Zero(1);
  m.demo_starts = Eigen::MatrixXd::Constant(1, 1, -0.2);
  return m;
}

CdsModel StableCdsModel() {
  CdsModel m;
  m.master = TwoComponentModel();
  m.slave = OneDimensionalModel(1.5);
  // One inference component with no correlation: E[xi_A | psi] = 0.
  m.inference.priors = Eigen::VectorXd::Ones(1);
  m.inference.means = Eigen::MatrixXd::Zero(2, 1);
  m.inference.means(0, 0) = 5;
  m.inference.covariances = {Eigen::Matrix2d::Identity() * 4};
  return m;
}

VerificationOptions FastOptions() {
  VerificationOptions o;
  o.grid_points = 2500;
  o.random_points = 2000;
  o.near_points = 500;
  o.random_starts = 5;
  return o;
}

TEST(StabilityVerificationTest, PassesAStableModel) {
  const VerificationReport r = VerifyStability(TwoComponentModel(), FastOptions());
  ASSERT_EQ(r.checks.size(), 4u);
  for (const auto& c : r.checks) EXPECT_TRUE(c.passed) << c.id << ": " << c.detail;
  EXPECT_TRUE(r.passed());
  EXPECT_LT(r.max_eigenvalue, -0.2);
  EXPECT_LT(r.worst_lyapunov, 0.0);
  EXPECT_EQ(r.rollouts, 7);
  EXPECT_EQ(r.rollouts_converged, 7);
  EXPECT_NE(r.Text().find("verdict: stable"), std::string::npos);
}

TEST(StabilityVerificationTest, FlagsAnUnstableComponent) {
  SedsModel m = TwoComponentModel();
  m.A[1] << 0.5, 0.0, 0.0, -2.0;  // expands along x near component 1
  const VerificationReport r = VerifyStability(m, FastOptions());
  EXPECT_FALSE(r.passed());
  EXPECT_FALSE(r.checks[0].passed);
  EXPECT_FALSE(r.checks[2].passed) << r.checks[2].detail;  // Vdot > 0 somewhere
  EXPECT_GT(r.worst_lyapunov, 0.0);
  EXPECT_FALSE(r.checks[3].passed) << r.checks[3].detail;  // rollouts run away
}

TEST(StabilityVerificationTest, FlagsAMarginTheModelDoesNotHave) {
  SedsModel m = TwoComponentModel();
  m.margin = 0.6;
  m.A[0] << -0.25, 2.0, -2.0, -0.25;  // eigmax(A + A^T) = -0.5: stable, but not below -margin
  const VerificationReport r = VerifyStability(m, FastOptions());
  EXPECT_FALSE(r.checks[0].passed) << r.checks[0].detail;
  EXPECT_TRUE(r.checks[1].passed);
  EXPECT_FALSE(r.passed());
}

TEST(StabilityVerificationTest, SlowConvergenceFailsTheRolloutCheck) {
  SedsModel m = TwoComponentModel();
  m.margin = 1e-4;
  m.A[0] << -1e-3, 0, 0, -1e-3;
  m.A[1] << -1e-3, 0, 0, -1e-3;
  VerificationOptions o = FastOptions();
  o.max_time = 10;
  const VerificationReport r = VerifyStability(m, o);
  EXPECT_TRUE(r.checks[0].passed);
  EXPECT_TRUE(r.checks[2].passed);
  EXPECT_FALSE(r.checks[3].passed);
  EXPECT_EQ(r.rollouts_converged, 0);
}

TEST(CdsVerificationTest, VerifiesBothPartsOfAStableModel) {
  const CdsModel m = StableCdsModel();
  const CdsVerificationReport r = VerifyCds(m, FastOptions());
  EXPECT_TRUE(r.passed());
  EXPECT_EQ(r.failed_part(), "");
  // Each part is the single-model verification of that part.
  const VerificationReport master = VerifyStability(m.master, FastOptions());
  const VerificationReport slave = VerifyStability(m.slave, FastOptions());
  EXPECT_EQ(r.master.Text(), master.Text());
  EXPECT_EQ(r.slave.Text(), slave.Text());
  EXPECT_EQ(&r.part("master"), &r.master);
  EXPECT_EQ(&r.part("slave"), &r.slave);
  EXPECT_EQ(&r.part("coupled"), &r.coupled);
  EXPECT_EQ(r.Text(), "master verification:\n" + master.Text() + "slave verification:\n" +
                          slave.Text() + "coupled verification:\n" + r.coupled.Text());
  ASSERT_EQ(r.coupled.checks.size(), 1u);
  EXPECT_EQ(r.coupled.checks[0].id, "e");
  EXPECT_TRUE(r.coupled.checks[0].passed) << r.coupled.checks[0].detail;
  EXPECT_EQ(r.coupled.rollouts, r.coupled.rollouts_converged);
  EXPECT_GT(r.coupled.rollouts, FastOptions().random_starts);  // the demo starts and the box
  EXPECT_GT(r.slowest_convergence, 0.0);
}

TEST(CdsVerificationTest, ACoupledSystemTooSlowForTheTimeLimitFails) {
  VerificationOptions o = FastOptions();
  o.max_time = 0.05;  // no reach gets there in 50 ms
  const CdsVerificationReport r = VerifyCds(StableCdsModel(), o);
  EXPECT_FALSE(r.passed());
  EXPECT_FALSE(r.coupled.passed());
  EXPECT_EQ(r.coupled.rollouts_converged, 0);
}

TEST(CdsVerificationTest, NamesThePartThatFails) {
  CdsModel m = StableCdsModel();
  m.slave.A[0](0, 0) = 0.5;  // the approach runs away from the grasp
  CdsVerificationReport r = VerifyCds(m, FastOptions());
  EXPECT_FALSE(r.passed());
  EXPECT_TRUE(r.master.passed());
  EXPECT_FALSE(r.slave.passed());
  EXPECT_EQ(r.failed_part(), "slave");
  EXPECT_FALSE(r.part("slave").checks[0].passed) << r.part("slave").checks[0].detail;

  m.master.A[1] << 0.5, 0.0, 0.0, -2.0;  // both fail: the master is named first
  r = VerifyCds(m, FastOptions());
  EXPECT_FALSE(r.master.passed());
  EXPECT_FALSE(r.slave.passed());
  EXPECT_EQ(r.failed_part(), "master");
  EXPECT_FALSE(r.coupled.passed());
  EXPECT_NE(r.coupled.checks[0].detail.find("not run"), std::string::npos);
}

TEST(CdsVerificationTest, PartRejectsAnUnknownName) {
  const CdsVerificationReport r = VerifyCds(StableCdsModel(), FastOptions());
  EXPECT_THROW(r.part("inference"), ArgumentError);
}

}  // namespace
}  // namespace kg
