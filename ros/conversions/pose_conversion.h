#pragma once
// geometry_msgs poses and transforms <-> kg::Pose (Eigen::Isometry3d).

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Transform.h>

#include "runtime/geometry/pose.h"

namespace kg::ros_bridge {

geometry_msgs::Pose ToRosPose(const Pose& X_AB);
geometry_msgs::Transform ToRosTransform(const Pose& X_AB);
// The quaternion is normalised; a zero quaternion (an unset message) reads as
// the identity rotation. Throws kg::ArgumentError for a non-finite value.
Pose FromRosPose(const geometry_msgs::Pose& msg);
Pose FromRosTransform(const geometry_msgs::Transform& msg);

}  // namespace kg::ros_bridge
