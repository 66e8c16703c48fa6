#pragma once
// The camera of a simulated episode: the simulated Xtion rendering the
// objects where physics holds them at each capture (so a frame taken
// mid-episode sees a pushed or dropped object where it is), each frame
// passed through an optional filter (the fault injector's).

#include <functional>

#include "runtime/hardware/camera.h"
#include "sim/camera/sim_camera.h"
#include "sim/physics/sim_world.h"

namespace kg {

class LiveCamera : public Camera {
 public:
  // Alters a captured frame in place (camera frame, metres).
  using FrameFilter = std::function<void(PointCloud& cloud_C)>;

  // `camera` must have been built from a scene with the world's objects, in
  // the same order; both must outlive this.
  LiveCamera(SimCamera& camera, const SimWorld& world, FrameFilter filter = {})
      : camera_(camera), world_(world), filter_(std::move(filter)) {}

  const CameraIntrinsics& intrinsics() const override { return camera_.intrinsics(); }
  Pose pose() const override { return camera_.pose(); }
  void Capture(PointCloud& cloud_C) override;

 private:
  SimCamera& camera_;
  const SimWorld& world_;
  FrameFilter filter_;
};

}  // namespace kg
