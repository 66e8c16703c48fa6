#include "runtime/arm/safety_limits.h"

#include <cmath>
#include <string>

namespace kg {

bool SafetyLimits::IsValid(std::string* error) const {
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  for (int k = 0; k < kArmDof; ++k) {
    if (!(joints.lower[k] < joints.upper[k]))
      return fail("joint " + std::to_string(k + 1) + ": lower limit must be below upper");
    if (!(joints.max_velocity[k] > 0.0))
      return fail("joint " + std::to_string(k + 1) + ": max velocity must be positive");
  }
  if (!(max_grip_force > 0.0)) return fail("max_grip_force must be positive");
  if (!std::isfinite(table_clearance)) return fail("table_clearance must be finite");
  if (!(position_tolerance >= 0.0) || !(velocity_tolerance >= 0.0))
    return fail("tolerances must not be negative");
  return true;
}

SafetyLimits Lwr4Wsg50SafetyLimits() {
  constexpr double kDeg = M_PI / 180.0;
  SafetyLimits s;
  const JointVector range = (JointVector() << 170, 120, 170, 120, 170, 120, 170).finished() * kDeg;
  s.joints.lower = -range;
  s.joints.upper = range;
  s.joints.max_velocity = (JointVector() << 110, 110, 128, 128, 204, 184, 184).finished() * kDeg;
  s.max_grip_force = 80.0;
  return s;
}

}  // namespace kg
