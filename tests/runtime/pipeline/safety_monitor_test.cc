#include "runtime/pipeline/safety_monitor.h"

#include <gtest/gtest.h>

#include "runtime/arm/kuka_lwr4.h"

namespace kg {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kDt = 0.001;

class SafetyMonitorTest : public ::testing::Test {
 protected:
  SafetyMonitorTest()
      : gripper_(),
        arm_(KukaLwr4(gripper_.X_GF().inverse())),
        monitor_(Lwr4Wsg50SafetyLimits(), ArmKinematics(arm_), Pose::Identity(), gripper_) {
    monitor_.Begin(arm_.home);
  }
  Wsg50Geometry gripper_;
  ArmModel arm_;
  SafetyMonitor monitor_;
};

TEST(SafetyLimitsTest, AreTheDatasheetFigures) {
  const SafetyLimits s = Lwr4Wsg50SafetyLimits();
  const double range[] = {170, 120, 170, 120, 170, 120, 170};
  const double speed[] = {110, 110, 128, 128, 204, 184, 184};
  for (int k = 0; k < kArmDof; ++k) {
    EXPECT_NEAR(s.joints.upper[k], range[k] * kDeg, 1e-12) << k;
    EXPECT_NEAR(s.joints.lower[k], -range[k] * kDeg, 1e-12) << k;
    EXPECT_NEAR(s.joints.max_velocity[k], speed[k] * kDeg, 1e-12) << k;
  }
  EXPECT_EQ(s.max_grip_force, 80.0);
  std::string why;
  EXPECT_TRUE(s.IsValid(&why)) << why;
  SafetyLimits bad = s;
  bad.joints.max_velocity[3] = 0.0;
  EXPECT_FALSE(bad.IsValid(&why));
  EXPECT_NE(why.find("joint 4"), std::string::npos) << why;
}

TEST_F(SafetyMonitorTest, ASlowStepInsideTheRangesPasses) {
  JointVector q = arm_.home;
  q[0] += 0.5 * 110.0 * kDeg * kDt;  // half the speed of joint 1
  EXPECT_TRUE(monitor_.CheckCommand(q, arm_.home, kDt, 0.08));
  monitor_.Accepted(q);
  monitor_.CheckMeasured(q, JointVector::Constant(0.1), 40.0);
  EXPECT_EQ(monitor_.report().total(), 0);
  EXPECT_EQ(monitor_.report().checks, 2);
}

TEST_F(SafetyMonitorTest, AStepFasterThanTheJointSpeedIsRefused) {
  JointVector q = arm_.home;
  q[1] += 1.1 * 110.0 * kDeg * kDt;  // 10 % above joint 2's 110 deg/s
  EXPECT_FALSE(monitor_.CheckCommand(q, arm_.home, kDt, 0.08));
  EXPECT_EQ(monitor_.report().count(SafetyInvariant::kJointVelocity), 1);
  EXPECT_NE(monitor_.last_violation().find("joint 2"), std::string::npos)
      << monitor_.last_violation();
  // The same command is a small step from where a push left the arm.
  JointVector q_pushed = q;
  q_pushed[1] -= 0.1 * 110.0 * kDeg * kDt;
  EXPECT_TRUE(monitor_.CheckCommand(q, q_pushed, kDt, 0.08));
}

TEST_F(SafetyMonitorTest, AJointOutsideItsRangeIsRefusedAndCounted) {
  JointVector q = arm_.home;
  q[3] = 121.0 * kDeg;  // joint 4 ranges +-120 deg
  monitor_.Begin(q);    // no step: only the range is at stake
  EXPECT_FALSE(monitor_.CheckCommand(q, q, kDt, 0.08));
  monitor_.CheckMeasured(q, JointVector::Zero(), 0.0);
  EXPECT_EQ(monitor_.report().count(SafetyInvariant::kJointPosition), 2);
  EXPECT_NE(monitor_.report().first.find("joint 4"), std::string::npos) << monitor_.report().first;
}

TEST_F(SafetyMonitorTest, MeasuredSpeedsAndGripForceBeyondTheLimitsAreCounted) {
  JointVector v = JointVector::Zero();
  v[4] = -205.0 * kDeg;  // joint 5: 204 deg/s
  monitor_.CheckMeasured(arm_.home, v, 81.0);
  EXPECT_EQ(monitor_.report().count(SafetyInvariant::kJointVelocity), 1);
  EXPECT_EQ(monitor_.report().count(SafetyInvariant::kGripForce), 1);
  EXPECT_FALSE(monitor_.CheckGripCommand(100.0));
  EXPECT_TRUE(monitor_.CheckGripCommand(40.0));
  EXPECT_EQ(monitor_.report().count(SafetyInvariant::kGripForce), 2);
}

// At home the tool points down at z = 0.494 m in the base frame (the base on
// the table top). A table just below the fingertips passes; one above them
// refuses the same command.
TEST_F(SafetyMonitorTest, AGripperCommandedBelowTheTableIsRefused) {
  const ArmKinematics kinematics(arm_);
  const double tip_z = kinematics.ToolPose(arm_.home).translation().z() - gripper_.tip_z();
  monitor_.SetTable(TablePlane(Eigen::Vector3d::UnitZ(), -(tip_z - 0.01)));
  EXPECT_TRUE(monitor_.CheckCommand(arm_.home, arm_.home, kDt, 0.08));
  monitor_.SetTable(TablePlane(Eigen::Vector3d::UnitZ(), -(tip_z + 0.005)));
  EXPECT_FALSE(monitor_.CheckCommand(arm_.home, arm_.home, kDt, 0.08));
  EXPECT_EQ(monitor_.report().count(SafetyInvariant::kTable), 1);
  EXPECT_NE(monitor_.last_violation().find("below the table"), std::string::npos);
  monitor_.Begin(arm_.home);  // a new episode knows no table yet
  EXPECT_TRUE(monitor_.CheckCommand(arm_.home, arm_.home, kDt, 0.08));
  EXPECT_EQ(monitor_.report().total(), 0);
}

}  // namespace
}  // namespace kg
