#pragma once
// Where the camera stands: a look-at pose and the default placement.

#include <Eigen/Core>

#include "runtime/geometry/pose.h"
#include "sim/scene/scene.h"

namespace kg {

// X_WC of an optical frame (z forward, x right, y down) at `eye_W` looking at
// `target_W` (world frame, metres), with image "up" as close to world +z as
// possible. Throws kg::ArgumentError when eye and target coincide or the view
// direction is vertical (use an explicit pose then).
Pose LookAt(const Eigen::Vector3d& eye_W, const Eigen::Vector3d& target_W);

// The horizontal unit vector (x, y; world frame) from the arm base towards
// the table centre, or the base's x axis when the two coincide: "forward" for
// the default camera and the random scene's reach region.
Eigen::Vector2d TableDirection(const Table& table, const Pose& X_WB);

// The default camera: on the arm's side of the table, looking down at the
// centre of the arm's reach region on the table top from about 1 m, as in the
// paper's setup (an Xtion on a mount beside the arm). With d =
// TableDirection(table, X_WB), the target is
// base + 0.55 d on the table top and the eye is 0.55 m behind the target
// along d (over the base) and 0.8 m above the table top: a 0.97 m view
// distance, 34 deg from vertical.
Pose DefaultCameraPose(const Table& table, const Pose& X_WB);

}  // namespace kg
