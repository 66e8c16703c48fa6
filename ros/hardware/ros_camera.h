#pragma once
// kg::Camera over ROS: the depth camera's PointCloud2 frames, its camera
// info and its pose from tf (HardwareLink).

#include "ros/hardware/hardware_link.h"
#include "runtime/hardware/camera.h"

namespace kg::ros_bridge {

class RosCamera : public Camera {
 public:
  explicit RosCamera(HardwareLink& link) : link_(link) {}
  const CameraIntrinsics& intrinsics() const override { return link_.intrinsics(); }
  Pose pose() const override { return link_.camera_pose(); }
  void Capture(PointCloud& cloud_C) override { link_.Capture(cloud_C); }

 private:
  HardwareLink& link_;
};

}  // namespace kg::ros_bridge
