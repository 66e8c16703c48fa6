#pragma once
// Hardware interface: a depth camera. The simulated Xtion implements it; a
// real driver or a ROS adapter could take its place. The runtime pipeline uses
// only this interface.

#include <Eigen/Core>

#include "runtime/geometry/point_cloud.h"
#include "runtime/geometry/pose.h"

namespace kg {

// Pinhole intrinsics of a depth camera. Pixel coordinates (u, v) in pixels:
// u along a row (rightwards, with x_C), v down a column (with y_C), integers
// at pixel centres, (0, 0) the top-left pixel's.
struct CameraIntrinsics {
  int width = 640;    // pixels
  int height = 480;   // pixels
  double fx = 570.3;  // focal length along u, pixels
  double fy = 570.3;  // focal length along v, pixels
  double cx = 319.5;  // principal point u, pixels
  double cy = 239.5;  // principal point v, pixels

  // (u, v), pixels, where the point p_C (metres, camera optical frame C:
  // z forward, x right, y down) appears. Needs p_C.z() > 0, not checked: the
  // caller decides what a point behind the camera means.
  Eigen::Vector2d Project(const Eigen::Vector3d& p_C) const {
    return Eigen::Vector2d(fx * p_C.x() / p_C.z() + cx, fy * p_C.y() / p_C.z() + cy);
  }
  // The ray through pixel (u, v): the point of frame C at depth z = 1 m that
  // projects there, metres. Project(d * Ray(u, v)) = (u, v) for every d > 0.
  Eigen::Vector3d Ray(double u, double v) const {
    return Eigen::Vector3d((u - cx) / fx, (v - cy) / fy, 1.0);
  }
};

class Camera {
 public:
  virtual ~Camera() = default;
  virtual const CameraIntrinsics& intrinsics() const = 0;
  // X_WC: the camera's optical frame (z forward, x right, y down) in the world.
  virtual Pose pose() const = 0;
  // Captures one organised frame (width x height, row-major, NaN where there
  // is no return) into `cloud_C`, in the camera frame, metres. Reuses the
  // cloud's storage. A frame the sensor did not deliver (a dropped frame)
  // leaves the cloud empty (0 points).
  virtual void Capture(PointCloud& cloud_C) = 0;
};

}  // namespace kg
