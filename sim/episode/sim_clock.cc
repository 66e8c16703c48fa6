#include "sim/episode/sim_clock.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>

#include "runtime/common/error.h"
#include "sim/physics/world_mjcf.h"

namespace kg {

SimClock::SimClock(SimWorld& world) : world_(world) {
  gripper_body_ = mj_name2id(world.model(), mjOBJ_BODY, kGripperBodyName);
  KG_CHECK_ARG(gripper_body_ >= 0, "the world has no '", kGripperBodyName, "' body");
}

void SimClock::SchedulePush(const Push& push) {
  KG_CHECK_ARG(push.duration >= 0.0, "push duration must not be negative");
  KG_CHECK_ARG(push.force_W.allFinite() && std::isfinite(push.start),
               "push start and force must be finite");
  push_ = push;
  has_push_ = true;
}

void SimClock::Advance(double dt) {
  const double t_end =
      world_.time() + std::max(dt, world_.options().timestep) - 0.5 * world_.options().timestep;
  mjtNum* f = world_.data()->xfrc_applied + 6 * gripper_body_;
  while (world_.time() < t_end) {
    const bool pushing =
        has_push_ && world_.time() >= push_.start && world_.time() < push_.start + push_.duration;
    for (int k = 0; k < 3; ++k) f[k] = pushing ? push_.force_W[k] : 0.0;
    world_.Step();
    if (step_hook_) step_hook_();
    robot_touched_table_ = robot_touched_table_ || world_.RobotTableContacts() > 0;
    if (pushing) {
      const SimArm& arm = world_.arm();
      const double d = (arm.ForwardKinematics(arm.positions()).translation() -
                        arm.ForwardKinematics(arm.commanded()).translation())
                           .norm();
      push_deflection_ = std::max(push_deflection_, d);
    }
  }
  for (int k = 0; k < 3; ++k) f[k] = 0.0;
}

}  // namespace kg
