#include "runtime/arm/arm_kinematics.h"

#include <gtest/gtest.h>

#include <random>

#include "runtime/arm/kuka_lwr4.h"
#include "runtime/common/error.h"

namespace kg {
namespace {

const Pose kTool =
    MakePose(AxisAngle(Eigen::Vector3d::UnitZ(), 0.3), Eigen::Vector3d(0.01, -0.02, 0.15));

JointVector RandomJoints(const JointLimits& lim, std::mt19937& rng) {
  JointVector q;
  for (int i = 0; i < kArmDof; ++i)
    q[i] = std::uniform_real_distribution<double>(lim.lower[i], lim.upper[i])(rng);
  return q;
}

TEST(ArmKinematicsTest, StraightUpAtZero) {
  const ArmKinematics kin(KukaLwr4(Pose::Identity()));
  const Pose X_BF = kin.FlangePose(JointVector::Zero());
  EXPECT_NEAR((X_BF.translation() - Eigen::Vector3d(0, 0, 0.3105 + 0.4 + 0.39 + 0.078)).norm(), 0.0,
              1e-12);
  EXPECT_NEAR(RotationAngle(X_BF.linear(), Eigen::Matrix3d::Identity()), 0.0, 1e-12);
}

TEST(ArmKinematicsTest, MatchesProductOfDhTransforms) {
  const ArmKinematics kin(KukaLwr4(kTool));
  std::mt19937 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    const JointVector q = RandomJoints(kin.limits(), rng);
    Pose X = Pose::Identity();
    const auto frames = kin.LinkFrames(q);
    for (int i = 0; i < kArmDof; ++i) {
      X = X * DhTransform(kin.model().dh[i], q[i]);
      EXPECT_LT((frames[i + 1].matrix() - X.matrix()).norm(), 1e-12) << "frame " << i + 1;
    }
    EXPECT_LT((kin.ToolPose(q).matrix() - (X * kTool).matrix()).norm(), 1e-12);
  }
}

TEST(ArmKinematicsTest, JacobianMatchesFiniteDifferences) {
  const ArmKinematics kin(KukaLwr4(kTool));
  std::mt19937 rng(11);
  const double h = 1e-6;
  for (int trial = 0; trial < 20; ++trial) {
    const JointVector q = RandomJoints(kin.limits(), rng);
    const ArmJacobian J = kin.ToolJacobian(q);
    const Pose X0 = kin.ToolPose(q);
    for (int j = 0; j < kArmDof; ++j) {
      JointVector qp = q;
      qp[j] += h;
      const Pose X1 = kin.ToolPose(qp);
      const Eigen::Vector3d v = (X1.translation() - X0.translation()) / h;
      const Eigen::AngleAxisd aa(X1.linear() * X0.linear().transpose());
      const Eigen::Vector3d w = aa.angle() * aa.axis() / h;
      EXPECT_LT((J.col(j).head<3>() - v).norm(), 1e-5) << "joint " << j;
      EXPECT_LT((J.col(j).tail<3>() - w).norm(), 1e-5) << "joint " << j;
    }
  }
}

TEST(ArmKinematicsTest, CopiesAreIndependent) {
  const ArmKinematics a(KukaLwr4(kTool));
  ArmKinematics b = a;
  const JointVector q = KukaLwr4(kTool).home;
  EXPECT_LT((a.ToolPose(q).matrix() - b.ToolPose(q).matrix()).norm(), 1e-15);
  ArmKinematics c = std::move(b);
  EXPECT_LT((a.ToolPose(q).matrix() - c.ToolPose(q).matrix()).norm(), 1e-15);
}

TEST(ArmKinematicsTest, RejectsInvalidModel) {
  ArmModel m = KukaLwr4(kTool);
  m.limits.lower[2] = m.limits.upper[2] + 0.1;
  EXPECT_THROW(ArmKinematics{m}, ArgumentError);
  m = KukaLwr4(kTool);
  m.home[0] = 4.0;
  EXPECT_THROW(ArmKinematics{m}, ArgumentError);
}

TEST(ArmKinematicsTest, WithinLimits) {
  const ArmKinematics kin(KukaLwr4(kTool));
  JointVector q = JointVector::Zero();
  EXPECT_TRUE(kin.WithinLimits(q));
  q[3] = kin.limits().upper[3] + 1e-6;
  EXPECT_FALSE(kin.WithinLimits(q));
}

}  // namespace
}  // namespace kg
