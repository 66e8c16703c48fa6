#pragma once
// An oriented box: the primitive of BADGr's shape approximation and of the
// WSG 50 gripper model.

#include <Eigen/Core>

#include "runtime/geometry/pose.h"

namespace kg {

struct OrientedBox {
  // Pose of the box frame B in the owner's frame F (the object frame O for
  // BADGr boxes, the tool frame G for gripper parts). B's origin is the box
  // centre and its axes are the box axes.
  Pose X_FB = Pose::Identity();
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();  // metres, along B's x, y, z

  Eigen::Vector3d center() const { return X_FB.translation(); }
  // Unit direction of box axis k (0..2) in F.
  Eigen::Vector3d axis(int k) const { return X_FB.linear().col(k); }
  double volume() const { return 8.0 * half_extents.prod(); }
  // True when p_F lies inside the box grown by `margin` metres on every side.
  bool Contains(const Eigen::Vector3d& p_F, double margin = 0.0) const;
  // The eight corners in F, (3 x 8); corner i has coordinate k at
  // +half_extents[k] when bit k of i is set, else at -half_extents[k].
  Eigen::Matrix<double, 3, 8> Corners() const;
  // The box seen from frame A, given X_AF (the box expressed in F).
  OrientedBox Transformed(const Pose& X_AF) const;
};

}  // namespace kg
