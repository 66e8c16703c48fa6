#pragma once
// kg::ControlClock over ROS against the lock-step simulation: Now() is the
// hardware's clock (the joint state's stamp), Advance(dt) asks the
// simulation for dt seconds and waits for the state after them
// (HardwareLink::Step).

#include "ros/hardware/hardware_link.h"
#include "runtime/pipeline/control_clock.h"

namespace kg::ros_bridge {

class LockstepClock : public ControlClock {
 public:
  explicit LockstepClock(HardwareLink& link) : link_(link) {}
  double Now() const override { return link_.now(); }
  void Advance(double dt) override { link_.Step(dt); }

 private:
  HardwareLink& link_;
};

}  // namespace kg::ros_bridge
