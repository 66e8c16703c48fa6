#pragma once
// The KUKA LWR 4 (LightWeight Robot 4+): standard DH parameters, joint limits
// and joint velocity limits.
//
//   joint  a (m)  alpha (rad)  d (m)    limit (deg)  max velocity (deg/s)
//   1      0      +pi/2        0.3105   +-170        110
//   2      0      -pi/2        0        +-120        110
//   3      0      -pi/2        0.4      +-170        128
//   4      0      +pi/2        0        +-120        128
//   5      0      +pi/2        0.39     +-170        204
//   6      0      -pi/2        0        +-120        184
//   7      0      0            0.078    +-170        184
//
// Frame 0 is the base B (z up through joint 1, at the bottom of the base
// plate); frame 7 is the flange F. At q = 0 the arm stands straight up. The
// limits are the data sheet's axis ranges and speeds (KUKA LWR 4+
// specification); the link lengths are the published 0.4 m / 0.39 m upper and
// lower arm and the 0.3105 m base-to-shoulder height.

#include "runtime/arm/arm_model.h"

namespace kg {

// The LWR 4 with the tool frame X_FT (grasp centre on the flange).
// Home: q = (0, -25, 0, 80, 0, -75, 0) deg, the flange pointing straight
// down at (0.546, 0, 0.494) m in the base frame (in front of the base, above
// a table whose top is level with the base plate).
ArmModel KukaLwr4(const Pose& X_FT);

}  // namespace kg
