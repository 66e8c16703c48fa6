#pragma once
// kg::Arm over ROS: measured joints from /joint_states, joint position
// commands as one-point JointTrajectory messages (HardwareLink). The limits
// and the forward kinematics are the arm model's (the same LWR 4 model the
// pipeline plans with), X_WB from tf. The topic has no answer: every command
// counts as accepted.

#include "ros/hardware/hardware_link.h"
#include "runtime/arm/arm_kinematics.h"
#include "runtime/hardware/arm.h"

namespace kg::ros_bridge {

class RosArm : public Arm {
 public:
  RosArm(HardwareLink& link, ArmKinematics kinematics, const Pose& X_WB)
      : link_(link), kinematics_(std::move(kinematics)), X_WB_(X_WB) {}
  const JointLimits& limits() const override { return kinematics_.limits(); }
  JointVector positions() const override { return link_.positions(); }
  JointVector velocities() const override { return link_.velocities(); }
  CommandStatus CommandPositions(const JointVector& q) override {
    link_.CommandArm(q);
    return CommandStatus::kAccepted;
  }
  Pose ForwardKinematics(const JointVector& q) const override {
    return X_WB_ * kinematics_.ToolPose(q);
  }

 private:
  HardwareLink& link_;
  ArmKinematics kinematics_;
  Pose X_WB_;
};

}  // namespace kg::ros_bridge
