#include "runtime/grasp/oriented_box.h"

namespace kg {

bool OrientedBox::Contains(const Eigen::Vector3d& p_F, double margin) const {
  const Eigen::Vector3d p_B = X_FB.inverse() * p_F;
  return (p_B.array().abs() <= half_extents.array() + margin).all();
}

Eigen::Matrix<double, 3, 8> OrientedBox::Corners() const {
  Eigen::Matrix<double, 3, 8> c;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d s((i & 1) ? 1.0 : -1.0, (i & 2) ? 1.0 : -1.0, (i & 4) ? 1.0 : -1.0);
    c.col(i) = X_FB * s.cwiseProduct(half_extents);
  }
  return c;
}

OrientedBox OrientedBox::Transformed(const Pose& X_AF) const { return {X_AF * X_FB, half_extents}; }

}  // namespace kg
