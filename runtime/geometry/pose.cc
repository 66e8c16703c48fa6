#include "runtime/geometry/pose.h"

#include <algorithm>
#include <cmath>

namespace kg {

Eigen::Matrix3d FrameFromZ(const Eigen::Vector3d& z_in, const Eigen::Vector3d& x_hint) {
  const Eigen::Vector3d z = z_in.normalized();
  Eigen::Vector3d x = x_hint - x_hint.dot(z) * z;
  if (x.norm() < 1e-6) {
    const Eigen::Vector3d alt =
        std::abs(z.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    x = alt - alt.dot(z) * z;
  }
  x.normalize();
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  return R;
}

double AngleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

}  // namespace kg
