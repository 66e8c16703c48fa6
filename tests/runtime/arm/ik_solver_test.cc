#include "runtime/arm/ik_solver.h"

#include <gtest/gtest.h>

#include <random>

#include "runtime/arm/kuka_lwr4.h"
#include "runtime/common/error.h"

namespace kg {
namespace {

const Pose kTool = Translation(Eigen::Vector3d(0.0, 0.0, 0.16));
constexpr double kDeg = M_PI / 180.0;

JointVector RandomJoints(const JointLimits& lim, std::mt19937& rng) {
  JointVector q;
  for (int i = 0; i < kArmDof; ++i)
    q[i] = std::uniform_real_distribution<double>(lim.lower[i], lim.upper[i])(rng);
  return q;
}

// FK -> IK round trip for random reachable poses, from the home seed.
TEST(IkSolverTest, RoundTripRandomReachablePoses) {
  const IkSolver ik(ArmKinematics(KukaLwr4(kTool)));
  const ArmKinematics& kin = ik.kinematics();
  std::mt19937 rng(2024);
  int converged = 0;
  const int trials = 200;
  for (int t = 0; t < trials; ++t) {
    const JointVector q_true = RandomJoints(kin.limits(), rng);
    const Pose X_BT = kin.ToolPose(q_true);
    const IkResult r = ik.Solve(X_BT, kin.model().home, rng);
    ASSERT_TRUE(r.success()) << "trial " << t << ": " << ToString(r.status) << " pos "
                             << r.position_error << " rot " << r.orientation_error;
    ++converged;
    EXPECT_TRUE(kin.WithinLimits(r.q)) << "trial " << t;
    const Pose X = kin.ToolPose(r.q);
    EXPECT_LT((X.translation() - X_BT.translation()).norm(), 1e-3) << "trial " << t;
    EXPECT_LT(RotationAngle(X.linear(), X_BT.linear()), 0.5 * kDeg) << "trial " << t;
  }
  EXPECT_EQ(converged, trials);
}

// Targets reached only by configurations near a joint limit: the solver must
// not step outside the limits to reach them.
TEST(IkSolverTest, RespectsLimitsNearTheBoundary) {
  const IkSolver ik(ArmKinematics(KukaLwr4(kTool)));
  const ArmKinematics& kin = ik.kinematics();
  std::mt19937 rng(5);
  for (int t = 0; t < 40; ++t) {
    JointVector q_true = RandomJoints(kin.limits(), rng);
    const int j = t % kArmDof;
    q_true[j] = (t % 2 ? kin.limits().upper[j] : kin.limits().lower[j]) * 0.999;
    const IkResult r = ik.Solve(kin.ToolPose(q_true), JointVector::Zero(), rng);
    ASSERT_TRUE(r.success()) << "trial " << t;
    EXPECT_TRUE(kin.WithinLimits(r.q)) << "trial " << t;
  }
}

TEST(IkSolverTest, OutOfReachIsRejectedQuickly) {
  const IkSolver ik(ArmKinematics(KukaLwr4(kTool)));
  std::mt19937 rng(1);
  const Pose far = Translation(Eigen::Vector3d(1.5, 0.0, 0.3));
  const IkResult r = ik.Solve(far, JointVector::Zero(), rng);
  EXPECT_EQ(r.status, IkStatus::kOutOfWorkspace);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_FALSE(ik.IsReachable(far, JointVector::Zero(), rng));
}

// Inside the reach sphere but unreachable in orientation under the limits:
// the tool pointing straight down at the base's own foot.
TEST(IkSolverTest, UnreachableWithinReachSphereFails) {
  IkOptions opt;
  opt.max_restarts = 5;
  const IkSolver ik(ArmKinematics(KukaLwr4(kTool)), opt);
  std::mt19937 rng(3);
  const Pose X_BT =
      MakePose(AxisAngle(Eigen::Vector3d::UnitX(), M_PI), Eigen::Vector3d(0.0, 0.0, 0.05));
  EXPECT_TRUE(ik.WithinWorkspace(X_BT));
  const IkResult r = ik.Solve(X_BT, JointVector::Zero(), rng);
  EXPECT_EQ(r.status, IkStatus::kNotConverged);
  EXPECT_EQ(r.attempts, 6);
  EXPECT_TRUE(ik.kinematics().WithinLimits(r.q));
  EXPECT_GT(r.position_error, 1e-3);
}

TEST(IkSolverTest, ReachabilityReturnsSolution) {
  const IkSolver ik(ArmKinematics(KukaLwr4(kTool)));
  std::mt19937 rng(9);
  const Pose X_BT =
      MakePose(AxisAngle(Eigen::Vector3d::UnitY(), M_PI), Eigen::Vector3d(0.5, 0.1, 0.2));
  JointVector q;
  ASSERT_TRUE(ik.IsReachable(X_BT, ik.kinematics().model().home, rng, &q));
  EXPECT_LT((ik.kinematics().ToolPose(q).translation() - X_BT.translation()).norm(), 1e-3);
}

TEST(IkSolverTest, SeedNearSolutionConvergesInOneAttempt) {
  const IkSolver ik(ArmKinematics(KukaLwr4(kTool)));
  std::mt19937 rng(4);
  const JointVector q0 = ik.kinematics().model().home;
  JointVector q1 = q0;
  q1.array() += 0.05;
  const IkResult r = ik.Solve(ik.kinematics().ToolPose(q1), q0, rng);
  ASSERT_TRUE(r.success());
  EXPECT_EQ(r.attempts, 1);
  EXPECT_LT(r.iterations, 20);
}

TEST(IkSolverTest, RejectsBadOptionsAndInputs) {
  IkOptions opt;
  opt.position_tolerance = 0.0;
  EXPECT_THROW(IkSolver(ArmKinematics(KukaLwr4(kTool)), opt), ArgumentError);
  const IkSolver ik(ArmKinematics(KukaLwr4(kTool)));
  std::mt19937 rng(0);
  JointVector bad = JointVector::Zero();
  bad[2] = std::nan("");
  EXPECT_THROW(ik.Solve(Pose::Identity(), bad, rng), ArgumentError);
}

}  // namespace
}  // namespace kg
