#include "ros/conversions/pose_conversion.h"

#include <cmath>

#include "runtime/common/error.h"

namespace kg::ros_bridge {
namespace {

Pose FromParts(double x, double y, double z, double qw, double qx, double qy, double qz) {
  const double n = std::sqrt(qw * qw + qx * qx + qy * qy + qz * qz);
  KG_CHECK_ARG(std::isfinite(x) && std::isfinite(y) && std::isfinite(z) && std::isfinite(n),
               "pose: non-finite value");
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  if (n > 0) q = Eigen::Quaterniond(qw / n, qx / n, qy / n, qz / n);
  return MakePose(q.toRotationMatrix(), Eigen::Vector3d(x, y, z));
}

}  // namespace

geometry_msgs::Pose ToRosPose(const Pose& X_AB) {
  const Eigen::Quaterniond q(X_AB.linear());
  geometry_msgs::Pose m;
  m.position.x = X_AB.translation().x();
  m.position.y = X_AB.translation().y();
  m.position.z = X_AB.translation().z();
  m.orientation.w = q.w();
  m.orientation.x = q.x();
  m.orientation.y = q.y();
  m.orientation.z = q.z();
  return m;
}

geometry_msgs::Transform ToRosTransform(const Pose& X_AB) {
  const geometry_msgs::Pose p = ToRosPose(X_AB);
  geometry_msgs::Transform t;
  t.translation.x = p.position.x;
  t.translation.y = p.position.y;
  t.translation.z = p.position.z;
  t.rotation = p.orientation;
  return t;
}

Pose FromRosPose(const geometry_msgs::Pose& m) {
  return FromParts(m.position.x, m.position.y, m.position.z, m.orientation.w, m.orientation.x,
                   m.orientation.y, m.orientation.z);
}

Pose FromRosTransform(const geometry_msgs::Transform& m) {
  return FromParts(m.translation.x, m.translation.y, m.translation.z, m.rotation.w, m.rotation.x,
                   m.rotation.y, m.rotation.z);
}

}  // namespace kg::ros_bridge
