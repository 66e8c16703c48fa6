#pragma once
// The simulated Asus Xtion PRO depth camera: ray casts the scene's triangle
// meshes (the table box and every object's mesh at X_WO) with Embree and adds
// the structured-light noise of depth_noise.h. Implements kg::Camera.
//
// Sensor model (SimCameraOptions defaults): 640 x 480 pixels, fx = fy = 570.3
// px (the Xtion PRO's / Kinect's depth focal length at VGA), principal point
// at the image centre (319.5, 239.5); returns only for depths z in
// [0.5, 3.5] m and incidence angles (between the ray and the surface normal)
// up to 78 deg; everything else is NaN.
//
// The hierarchies are built once in the constructor; SetObjectPose moves an
// object (an Embree instance) cheaply, so a physics loop can keep the camera
// in step with the poses it holds.

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "runtime/hardware/camera.h"
#include "runtime/raycast/ray_caster.h"
#include "sim/camera/depth_noise.h"
#include "sim/camera/gaussian_sampler.h"
#include "sim/scene/scene.h"

namespace kg {

struct SimCameraOptions {
  CameraIntrinsics intrinsics;    // 640 x 480, fx = fy = 570.3 px, centre (319.5, 239.5)
  DepthNoiseOptions noise;        // structured-light noise, on by default
  double min_depth_m = 0.5;       // nearer returns are dropped (NaN)
  double max_depth_m = 3.5;       // farther returns are dropped (NaN)
  double max_incidence_deg = 78;  // ray-to-normal angles above this give no return
  double frame_rate_hz = 0;       // > 0: Capture() waits for the next frame slot; 0: free running
  int threads = 1;                // rows are split over this many threads; 0 = all cores
  bool render_table = true;       // false: only the objects are rendered

  // False (with a reason in *error when non-null) for bad intrinsics, ranges,
  // angles, rates, thread counts or noise options.
  bool IsValid(std::string* error) const;
};

// Timings and counts of the last Capture().
struct CaptureInfo {
  std::int64_t frame_index = -1;  // 0 for the first frame since construction or Reseed()
  double ray_cast_ms = 0;         // wall time of ray casting and noise, milliseconds
  double cpu_ms = 0;              // CPU time of the same, summed over the threads, milliseconds
  double waited_ms = 0;           // time spent waiting for the frame slot, milliseconds
  std::int64_t valid_points = 0;  // pixels with a return
};

class SimCamera : public Camera {
 public:
  // Pixel labels of CaptureLabelled(): an object's index in scene.objects, or one of these.
  static constexpr int kTableLabel = -1;
  static constexpr int kNoReturnLabel = -2;

  // Builds the hierarchies of scene.table (unless options.render_table is
  // false) and every object's geometry.mesh at its X_WO; the camera stands at
  // scene.X_WC and its noise is seeded by scene.seed. Throws kg::ArgumentError
  // for invalid options or an object without a mesh (load the scene's
  // geometry first, see scene_geometry.h).
  SimCamera(const Scene& scene, const SimCameraOptions& options = {});

  const CameraIntrinsics& intrinsics() const override { return options_.intrinsics; }
  Pose pose() const override { return X_WC_; }
  // One organised frame (width x height, row-major), camera frame, metres,
  // NaN where there is no return.
  void Capture(PointCloud& cloud_C) override;
  // Capture() plus, per pixel, which object the return came from (labels has
  // width * height entries: object index, kTableLabel or kNoReturnLabel).
  void CaptureLabelled(PointCloud& cloud_C, std::vector<int>& labels);

  // Moves the camera (X_WC: optical frame in the world).
  void SetPose(const Pose& X_WC) { X_WC_ = X_WC; }
  // Moves object `index` (into scene.objects) to X_WO.
  void SetObjectPose(int index, const Pose& X_WO);
  int num_objects() const { return static_cast<int>(object_mesh_ids_.size()); }
  // Restarts the noise sequence: frame k after Reseed(s) is the same for the same scene.
  void Reseed(unsigned seed);

  const SimCameraOptions& options() const { return options_; }
  const CaptureInfo& last_capture() const { return info_; }

 private:
  // Renders rows first_row, first_row + row_step, ...; returns the CPU time
  // this thread spent, milliseconds.
  double RenderRows(int first_row, int row_step, PointCloud& cloud_C, std::vector<int>* labels);

  SimCameraOptions options_;
  RayCaster caster_;
  GaussianSampler gaussian_;
  int table_mesh_id_ = -1;
  std::vector<int> object_mesh_ids_;  // ray caster id of scene.objects[i]
  std::vector<int> label_of_mesh_;    // pixel label of each ray caster mesh
  std::vector<int> scratch_labels_;
  std::vector<float> ray_x_;  // (width) (u - cx) / fx: x of pixel column u's ray at z = 1
  std::vector<float>
      ray_y_;  // (height) (v - cy) / fy   // labels of Capture(), which does not return them
  Pose X_WC_;
  unsigned seed_ = 0;
  std::int64_t next_frame_ = 0;
  bool has_frame_time_ = false;
  std::chrono::steady_clock::time_point last_frame_time_;
  CaptureInfo info_;
};

}  // namespace kg
