#pragma once
// The antipodal (force-closure) test of a two-finger grasp.
//
// Model: two soft-finger point contacts with Coulomb friction coefficient mu
// (plus torsional friction about the normals). Such a grasp is force closure
// exactly when the line through the two contacts lies strictly inside both
// friction cones (Nguyen 1988): the angle between the line and each inward
// surface normal is below atan(mu). Hard point contacts could not resist a
// torque about that line; the WSG 50's rubber-faced pads are soft fingers.

#include "grasp_db/hypotheses/finger_closing.h"

namespace kg {

struct AntipodalTest {
  double angle_a = M_PI;  // radians between the contact line and the inward normal at A
  double angle_b = M_PI;  // same at B
  double cone = 0.0;      // radians, atan(mu)
  bool force_closure = false;
  // 1 - max(angle_a, angle_b) / cone, clamped to [0, 1]: 1 for a perfectly
  // antipodal pair, 0 at or beyond the cone's edge.
  double quality() const;
};

// Throws kg::ArgumentError for friction <= 0.
AntipodalTest TestAntipodal(const ContactPair& contacts, double friction);

}  // namespace kg
