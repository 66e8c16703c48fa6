#include "ros/conversions/joint_state_conversion.h"

namespace kg::ros_bridge {

const std::array<std::string, kArmDof>& ArmJointNames() {
  static const std::array<std::string, kArmDof> names = {
      "lwr_a1_joint", "lwr_a2_joint", "lwr_a3_joint", "lwr_a4_joint",
      "lwr_a5_joint", "lwr_a6_joint", "lwr_a7_joint"};
  return names;
}

void ToJointState(const JointVector& q, const JointVector& qd, sensor_msgs::JointState& out) {
  const auto& names = ArmJointNames();
  out.name.assign(names.begin(), names.end());
  out.position.assign(q.data(), q.data() + kArmDof);
  out.velocity.assign(qd.data(), qd.data() + kArmDof);
  out.effort.clear();
}

bool FromJointState(const sensor_msgs::JointState& msg, JointVector& q, JointVector& qd,
                    std::string* error) {
  const std::size_t n = msg.name.size();
  if (msg.position.size() != n || (!msg.velocity.empty() && msg.velocity.size() != n)) {
    if (error) *error = "joint state: position/velocity lengths differ from the names'";
    return false;
  }
  const auto& names = ArmJointNames();
  for (int j = 0; j < kArmDof; ++j) {
    std::size_t k = 0;
    while (k < n && msg.name[k] != names[j]) ++k;
    if (k == n) {
      if (error) *error = "joint state: no joint " + names[j];
      return false;
    }
    q[j] = msg.position[k];
    qd[j] = msg.velocity.empty() ? 0.0 : msg.velocity[k];
  }
  return true;
}

}  // namespace kg::ros_bridge
