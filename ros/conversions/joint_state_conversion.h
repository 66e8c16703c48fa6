#pragma once
// sensor_msgs/JointState <-> the arm's joint vectors, by joint name.

#include <sensor_msgs/JointState.h>

#include <array>
#include <string>

#include "runtime/hardware/arm.h"

namespace kg::ros_bridge {

// The LWR 4's joint names as its ROS drivers publish them: lwr_a1_joint ...
// lwr_a7_joint.
const std::array<std::string, kArmDof>& ArmJointNames();

// Fills the arm's joints (positions rad, velocities rad/s) into `out`
// (names, position, velocity; effort left empty), keeping its header.
void ToJointState(const JointVector& q, const JointVector& qd, sensor_msgs::JointState& out);

// Reads the arm's joints from `msg` by name (other joints, a gripper's, are
// ignored; a message without velocities gives zero velocities). Returns
// false and sets `error` when a joint is missing or the arrays' lengths
// differ from the names'.
bool FromJointState(const sensor_msgs::JointState& msg, JointVector& q, JointVector& qd,
                    std::string* error);

}  // namespace kg::ros_bridge
