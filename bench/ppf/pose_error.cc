#include "bench/ppf/pose_error.h"

#include <cmath>

namespace kg {

PoseError EvaluatePose(const Pose& X_est, const Pose& X_true, Symmetry symmetry, double diameter,
                       const Eigen::Matrix3Xf& points_O) {
  PoseError e;
  e.axis_deg = AngleBetween(X_est.linear().col(2), X_true.linear().col(2)) * 180.0 / M_PI;
  e.translation = (X_est.translation() - X_true.translation()).norm();
  if (symmetry == Symmetry::kContinuousZ) {
    e.recognised = e.axis_deg < 5.0 && e.translation < 0.05 * diameter;
    return e;
  }
  const Eigen::Matrix3Xd p = points_O.cast<double>();
  const Eigen::Matrix3Xd a = X_est * p, b = X_true * p;
  e.add = p.cols() > 0 ? (a - b).colwise().norm().mean() : 0.0;
  e.recognised = e.add < 0.1 * diameter;
  return e;
}

}  // namespace kg
