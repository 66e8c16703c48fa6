#pragma once
// The antipodal (force-closure) test of a parallel-jaw grasp.
//
// Model: two soft-finger contacts with Coulomb friction coefficient mu (plus
// torsional friction about the normals). Two such contacts are force closure
// when the line along which they push lies strictly inside both friction
// cones (Nguyen 1988): its angle to each inward surface normal is below
// atan(mu). With the WSG 50's flat, compliant pads the pushing line is the
// squeeze axis x_G (the pads seat on the object and press along their
// normals), so the test takes the angle between x_G and each contact patch's
// inward normal, as parallel-jaw planners do (e.g. Dex-Net's antipodal
// sampler). Hard point contacts could not resist a torque about that line;
// rubber-faced pads are soft fingers.

#include "grasp_db/hypotheses/finger_closing.h"

namespace kg {

struct AntipodalTest {
  double angle_a = M_PI;  // radians between +x_G (A's push) and the inward normal at A
  double angle_b = M_PI;  // radians between -x_G (B's push) and the inward normal at B
  double cone = 0.0;      // radians, atan(mu)
  bool force_closure = false;
  // 1 - max(angle_a, angle_b) / cone, clamped to [0, 1]: 1 for a perfectly
  // antipodal pair, 0 at or beyond the cone's edge.
  double quality() const;
};

// Throws kg::ArgumentError for friction <= 0.
AntipodalTest TestAntipodal(const ContactPair& contacts, double friction);

}  // namespace kg
