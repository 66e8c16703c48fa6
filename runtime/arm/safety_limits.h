#pragma once
// The safety limits the pipeline checks every control step, stated on their
// own (not taken from the IK's arm model, so that a wrong model is caught):
//
//   KUKA LWR 4+ axis ranges and speeds (KUKA LWR 4+ specification, "axis
//   data" table; the same figures as the KUKA LBR 4+ brochure):
//     axis            A1    A2    A3    A4    A5    A6    A7
//     range (deg)   +-170 +-120 +-170 +-120 +-170 +-120 +-170
//     speed (deg/s)   110   110   128   128   204   184   184
//   Weiss WSG 50 grip force: 5-80 N (WSG 50 datasheet, "grip force").
//
// The table: no part of the gripper (palm and fingers at the commanded
// opening) and no arm frame from the elbow on may be commanded below the
// perceived table plane.

#include <string>

#include "runtime/hardware/arm.h"

namespace kg {

struct SafetyLimits {
  JointLimits joints;                // rad, rad/s (the datasheet's, see above)
  double max_grip_force = 80.0;      // N, WSG 50 datasheet
  double table_clearance = 0.0;      // m a commanded gripper corner must stay above the table plane
  double position_tolerance = 1e-9;  // rad beyond the range still within (round-off)
  double velocity_tolerance = 1e-9;  // rad/s beyond the speed still within (round-off)

  // False (and why) for a range with lower >= upper, a non-positive speed or
  // force, or a negative tolerance.
  bool IsValid(std::string* error) const;
};

// The KUKA LWR 4+ and WSG 50 datasheet limits above.
SafetyLimits Lwr4Wsg50SafetyLimits();

}  // namespace kg
