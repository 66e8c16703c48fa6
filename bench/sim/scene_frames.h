#pragma once
// The camera frames of `kgrasp sim scene`: labelled frames of the simulated
// Xtion, timed, with the returns counted per source, and the picture of a
// frame (false-colour depth beside the source of every return).

#include <functional>
#include <vector>

#include "runtime/geometry/point_cloud.h"
#include "sim/camera/sim_camera.h"
#include "sim/scene/scene.h"
#include "viz/figure.h"

namespace kg {

struct SceneFrames {
  PointCloud cloud;         // the last frame: organised, camera frame C, metres, NaN: no return
  std::vector<int> labels;  // (width * height) its pixels' sources: object index,
                            // SimCamera::kTableLabel or SimCamera::kNoReturnLabel
  std::vector<int> object_points;  // (objects) returns of each scene object in the last frame
  int table_points = 0;            // returns of the table in the last frame
  // Per-frame times (CaptureInfo::ray_cast_ms and cpu_ms): the median is the
  // sample at rank n / 2 of the sorted frames (the upper one of an even count).
  double median_wall_ms = 0, min_wall_ms = 0;
  double median_cpu_ms = 0, min_cpu_ms = 0;
};

// Called after each frame with the count captured so far.
using SceneFramesProgress = std::function<void(int done, int total)>;

// Captures `frames` labelled frames with `camera`. Throws kg::ArgumentError
// unless frames >= 1.
SceneFrames CaptureSceneFrames(SimCamera& camera, int frames,
                               const SceneFramesProgress& progress = nullptr);

// A 1320 x 560 picture of a frame of `scene`: depth z (dark near, bright far,
// black where there is no return) and the source of each pixel (table dark,
// objects by index). labels: as in SceneFrames. Throws kg::ArgumentError
// when labels does not have one entry per pixel.
viz::Figure SceneFrameFigure(const PointCloud& cloud, const std::vector<int>& labels,
                             const Scene& scene);

}  // namespace kg
