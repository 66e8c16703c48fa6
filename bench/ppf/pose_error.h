#pragma once
// Pose errors and the recognition criteria of `kgrasp bench ppf`:
//   symmetric about z: axis error < 5 deg and translation < 0.05 diameter
//                      (yaw ignored; the origin lies on the axis);
//   otherwise:         ADD (mean distance of the model points under the two
//                      poses) < 0.1 diameter.

#include <Eigen/Core>

#include "runtime/geometry/pose.h"
#include "runtime/geometry/symmetry.h"

namespace kg {

struct PoseError {
  double axis_deg = 0;     // angle between the object z axes, degrees
  double translation = 0;  // distance between the origins, metres
  double add = 0;          // mean model point distance, metres (asymmetric objects; 0 otherwise)
  bool recognised = false;
};

// Error of X_est against X_true (same frame) for an object of `diameter`
// metres; `points_O` (3 x N, object frame) are used for ADD.
PoseError EvaluatePose(const Pose& X_est, const Pose& X_true, Symmetry symmetry, double diameter,
                       const Eigen::Matrix3Xf& points_O);

}  // namespace kg
