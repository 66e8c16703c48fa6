#pragma once
// Point clouds as the runtime passes them between stages. PCL types appear
// only at the edges (runtime/cloud_io), never in these headers.

#include <Eigen/Core>
#include <cmath>

namespace kg {

// A cloud of 3-D points, organised (an image of width x height, row-major,
// missing returns as NaN) or unorganised (height == 1, width == size).
struct PointCloud {
  Eigen::Matrix3Xf points;   // (3 x N), metres, in the frame named by the owner
  Eigen::Matrix3Xf normals;  // (3 x N) unit normals, or (3 x 0) when absent
  int width = 0;             // columns of an organised cloud, or N
  int height = 1;            // rows of an organised cloud, or 1

  Eigen::Index size() const { return points.cols(); }
  bool empty() const { return points.cols() == 0; }
  bool organised() const { return height > 1; }
  bool has_normals() const { return normals.cols() == points.cols() && points.cols() > 0; }
  // True when point i is a real return (all coordinates finite).
  bool valid(Eigen::Index i) const { return points.col(i).allFinite(); }
};

// Number of finite points.
inline Eigen::Index CountValid(const PointCloud& cloud) {
  Eigen::Index n = 0;
  for (Eigen::Index i = 0; i < cloud.size(); ++i) n += cloud.valid(i) ? 1 : 0;
  return n;
}

}  // namespace kg
