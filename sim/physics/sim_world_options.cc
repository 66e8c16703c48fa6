#include "sim/physics/sim_world_options.h"

#include <cmath>

namespace kg {

bool SimWorldOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(timestep) || timestep > 0.01) return fail("timestep must be in (0, 0.01] s");
  if (!positive(impratio)) return fail("impratio must be positive");
  if (!positive(friction)) return fail("friction must be positive");
  if (!positive(contact_timeconst) || contact_timeconst < 2.0 * timestep)
    return fail("contact_timeconst must be at least two timesteps");
  if (!positive(finger_torsional_friction))
    return fail("finger_torsional_friction must be positive");
  if (finger_cells_along < 1 || finger_cells_across < 1 ||
      finger_cells_along * finger_cells_across > 64)
    return fail(
        "finger_cells_along and finger_cells_across must be >= 1 with at most 64 cells per finger");
  if (!positive(object_density)) return fail("object_density must be positive");
  for (int i = 0; i < kArmDof; ++i) {
    if (!positive(arm_kp[i])) return fail("arm_kp must be positive");
    if (!(arm_damping[i] >= 0.0)) return fail("arm_damping must not be negative");
    if (!(arm_armature[i] >= 0.0)) return fail("arm_armature must not be negative");
    if (!positive(arm_max_torque[i])) return fail("arm_max_torque must be positive");
  }
  std::string why;
  if (!gripper.IsValid(&why)) return fail("gripper: " + why);
  if (!positive(finger_kp) || !(finger_kd >= 0.0))
    return fail("finger_kp must be positive, finger_kd >= 0");
  if (!positive(finger_speed)) return fail("finger_speed must be positive");
  if (!positive(finger_mass) || 2.0 * finger_mass >= gripper.mass)
    return fail("finger_mass must be positive and the two fingers lighter than the gripper");
  if (njmax < 1 || nconmax < 1) return fail("njmax and nconmax must be positive");
  return true;
}

}  // namespace kg
