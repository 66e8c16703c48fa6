#pragma once
// Hardware interface: a depth camera. The simulated Xtion implements it; a
// real driver or a ROS adapter could take its place. The runtime pipeline uses
// only this interface.

#include <Eigen/Core>

#include "runtime/geometry/point_cloud.h"
#include "runtime/geometry/pose.h"

namespace kg {

// Pinhole intrinsics of a depth camera, pixels.
struct CameraIntrinsics {
  int width = 640;
  int height = 480;
  double fx = 570.3;
  double fy = 570.3;
  double cx = 319.5;
  double cy = 239.5;
};

class Camera {
 public:
  virtual ~Camera() = default;
  virtual const CameraIntrinsics& intrinsics() const = 0;
  // X_WC: the camera's optical frame (z forward, x right, y down) in the world.
  virtual Pose pose() const = 0;
  // Captures one organised frame (width x height, row-major, NaN where there
  // is no return) into `cloud_C`, in the camera frame, metres. Reuses the
  // cloud's storage.
  virtual void Capture(PointCloud& cloud_C) = 0;
};

}  // namespace kg
