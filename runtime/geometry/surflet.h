#pragma once
// Surflets: oriented surface points (point + unit outward normal).

#include <Eigen/Core>

namespace kg {

// A set of surflets stored column-wise, in the frame named by the owner
// (object frame for models, camera or world frame for scenes).
struct Surflets {
  Eigen::Matrix3Xd points;   // (3 x N), metres
  Eigen::Matrix3Xd normals;  // (3 x N), unit length, outward

  Eigen::Index size() const { return points.cols(); }
  bool empty() const { return points.cols() == 0; }
  void resize(Eigen::Index n) {
    points.resize(3, n);
    normals.resize(3, n);
  }
};

}  // namespace kg
