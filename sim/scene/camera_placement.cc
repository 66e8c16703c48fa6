#include "sim/scene/camera_placement.h"

#include "runtime/common/error.h"

namespace kg {

Pose LookAt(const Eigen::Vector3d& eye_W, const Eigen::Vector3d& target_W) {
  const Eigen::Vector3d view = target_W - eye_W;
  KG_CHECK_ARG(view.norm() > 1e-9, "eye and target coincide at ", eye_W.transpose());
  const Eigen::Vector3d z = view.normalized();
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d up_in_image = up - up.dot(z) * z;
  KG_CHECK_ARG(up_in_image.norm() > 1e-6,
               "view direction is vertical; give the camera pose explicitly");
  const Eigen::Vector3d y = -up_in_image.normalized();
  Eigen::Matrix3d R;
  R.col(0) = y.cross(z);
  R.col(1) = y;
  R.col(2) = z;
  return MakePose(R, eye_W);
}

Eigen::Vector2d TableDirection(const Table& table, const Pose& X_WB) {
  Eigen::Vector2d d = table.centre - X_WB.translation().head<2>();
  if (d.norm() < 1e-6) d = X_WB.linear().col(0).head<2>();
  if (d.norm() < 1e-6) d = Eigen::Vector2d::UnitX();
  return d.normalized();
}

Pose DefaultCameraPose(const Table& table, const Pose& X_WB) {
  const Eigen::Vector2d base = X_WB.translation().head<2>();
  const Eigen::Vector2d d = TableDirection(table, X_WB);
  const Eigen::Vector2d target = base + 0.55 * d;
  const Eigen::Vector2d eye = target - 0.55 * d;
  return LookAt(Eigen::Vector3d(eye.x(), eye.y(), table.height + 0.8),
                Eigen::Vector3d(target.x(), target.y(), table.height));
}

}  // namespace kg
