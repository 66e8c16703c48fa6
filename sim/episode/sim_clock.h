#pragma once
// The control clock of a simulated episode: Advance(dt) steps the MuJoCo
// world by dt, applies a scheduled push (an external force on the gripper,
// world frame) while it lasts, and notes any robot-table contact.

#include <Eigen/Core>
#include <functional>

#include "runtime/pipeline/control_clock.h"
#include "sim/physics/sim_world.h"

namespace kg {

// A push on the arm: a constant force on the gripper body for a while.
struct Push {
  double start = 0.0;     // s of world time when it begins
  double duration = 0.0;  // s
  Eigen::Vector3d force_W =
      Eigen::Vector3d::Zero();  // N, world frame, at the gripper's frame origin
};

class SimClock : public ControlClock {
 public:
  // Throws kg::ArgumentError when the world has no gripper body.
  explicit SimClock(SimWorld& world);
  double Now() const override { return world_.time(); }
  // Steps the world for dt seconds (at least one physics step).
  void Advance(double dt) override;
  // Replaces any scheduled push. Throws kg::ArgumentError for a negative
  // duration or a non-finite force.
  void SchedulePush(const Push& push);
  // The largest distance (m) between the tool origin and where it would be
  // under the commanded joint positions, sampled while the push lasted (0
  // before any push).
  double push_deflection() const { return push_deflection_; }
  // Called after every physics step (fault injection); replaces any earlier hook.
  void SetStepHook(std::function<void()> hook) { step_hook_ = std::move(hook); }
  // True once the arm or the gripper has touched the table.
  bool robot_touched_table() const { return robot_touched_table_; }

 private:
  SimWorld& world_;
  int gripper_body_ = -1;
  Push push_;
  bool has_push_ = false;
  double push_deflection_ = 0.0;
  bool robot_touched_table_ = false;
  std::function<void()> step_hook_;
};

}  // namespace kg
