#pragma once
// kg::Gripper over ROS: goals of the GripperCommand action, the state from
// the gripper driver's GripperState topic (HardwareLink).

#include "ros/hardware/hardware_link.h"
#include "runtime/hardware/gripper.h"

namespace kg::ros_bridge {

class RosGripper : public Gripper {
 public:
  explicit RosGripper(HardwareLink& link) : link_(link) {}
  void Move(double width, double force_limit) override {
    link_.SendGripperGoal(width, force_limit);
  }
  double width() const override { return link_.gripper().width; }
  bool holding() const override { return link_.gripper().holding; }
  double force() const override { return link_.gripper().force; }
  double max_width() const override { return link_.gripper().max_width; }

 private:
  HardwareLink& link_;
};

}  // namespace kg::ros_bridge
