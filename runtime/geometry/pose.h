#pragma once
// Poses and frame naming.
//
// Convention (after Drake): X_AB is the pose of frame B in frame A, so a point
// p_B expressed in B is p_A = X_AB * p_B and poses compose as
// X_AC = X_AB * X_BC. Frames used across kgrasp:
//   W  world (table top at z = table height, z up)
//   O  object (symmetry axis = z, origin on the axis at the object's bottom)
//   G  grasp / tool (origin at the grasp centre between the fingertips,
//      z = approach direction, x = closing direction of the fingers)
//   C  camera (optical frame: z forward, x right, y down)
//   B  arm base
// Units are metres and radians throughout.

#include <Eigen/Geometry>

namespace kg {

using Pose = Eigen::Isometry3d;

// Pose from a rotation and a translation.
inline Pose MakePose(const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
  Pose X = Pose::Identity();
  X.linear() = R;
  X.translation() = p;
  return X;
}

// Pose from a translation only.
inline Pose Translation(const Eigen::Vector3d& p) {
  return MakePose(Eigen::Matrix3d::Identity(), p);
}

// Rotation about a unit axis by `angle` radians.
inline Eigen::Matrix3d AxisAngle(const Eigen::Vector3d& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

// Angle in radians of the rotation R_AB^T R_AC (0 when the two agree).
inline double RotationAngle(const Eigen::Matrix3d& R_a, const Eigen::Matrix3d& R_b) {
  return Eigen::AngleAxisd(R_a.transpose() * R_b).angle();
}

// A rotation whose z axis is `z` (unit); x is chosen orthogonal, preferring
// `x_hint` projected onto the plane orthogonal to z.
Eigen::Matrix3d FrameFromZ(const Eigen::Vector3d& z,
                           const Eigen::Vector3d& x_hint = Eigen::Vector3d::UnitX());

// Angle in radians between two (not necessarily unit) vectors, in [0, pi].
double AngleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

}  // namespace kg
