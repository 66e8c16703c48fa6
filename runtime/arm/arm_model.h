#pragma once
// A serial 7-DOF arm described by standard (Denavit-Hartenberg 1955) DH
// parameters, its joint limits and a tool frame on the flange.

#include <array>
#include <string>

#include "runtime/geometry/pose.h"
#include "runtime/hardware/arm.h"

namespace kg {

// One row of the standard DH table. Link i maps frame i-1 to frame i by
// RotZ(theta_offset + q_i) * TransZ(d) * TransX(a) * RotX(alpha); joint i
// turns about z of frame i-1.
struct DhRow {
  double a = 0.0;             // metres
  double alpha = 0.0;         // radians
  double d = 0.0;             // metres
  double theta_offset = 0.0;  // radians, added to the joint angle
};

struct ArmModel {
  std::string name;
  std::array<DhRow, kArmDof> dh;  // frame 0 = arm base B, frame 7 = flange F
  JointLimits limits;
  JointVector home = JointVector::Zero();  // default configuration, rad
  Pose X_FT = Pose::Identity();            // tool frame T (grasp centre) on the flange F

  // False (and a reason in `error` when given) unless the limits are ordered
  // and finite, velocities positive, home inside the limits and X_FT rigid.
  bool IsValid(std::string* error = nullptr) const;
};

// The pose of frame i in frame i-1 for row `row` at joint angle `q` (rad).
Pose DhTransform(const DhRow& row, double q);

}  // namespace kg
