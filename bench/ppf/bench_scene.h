#pragma once
// One synthetic scene of `kgrasp bench ppf`: an object upright at a random
// position and yaw on the table (sim/scene's generator), rendered by the
// simulated Xtion with its noise scaled by a level, segmented (table-top
// segmentation), and partly occluded by cutting away a random fraction of
// the object's cluster from one side in the image, as an occluder entering
// the view would.

#include <string>
#include <vector>

#include "bench/ppf/bench_objects.h"
#include "runtime/geometry/point_cloud.h"
#include "runtime/geometry/pose.h"
#include "runtime/segmentation/table_top_segmenter.h"

namespace kg {

struct BenchSceneOptions {
  double noise_level =
      1.0;  // x the Xtion model (axial and lateral sigma); 0: exact depth, no quantisation
  double max_occlusion = 0.3;  // the cut removes a fraction drawn uniformly from [0, max_occlusion]
  int resolution_scale =
      1;  // 2: a 1280 x 960 frame with twice the focal length (same view, 4x the
          // points; lateral noise in pixels scaled along), for |S| ~ 5000 on one object
  TableTopOptions segmentation;
  unsigned seed = 0;  // placement, camera noise and cut
  bool IsValid(std::string* error) const;
};

struct BenchScene {
  PointCloud cloud_C;        // organised 640 x 480 frame (x resolution_scale), camera frame, metres
  std::vector<int> cluster;  // the object's cluster after the cut (indices into cloud_C); empty
                             // when segmentation did not separate the object
  Pose X_CO;                 // ground-truth object pose in the camera frame
  Pose X_WC;                 // camera in the world
  double occlusion = 0;      // fraction of the cluster cut away
  int object_pixels = 0;     // pixels that see the object
  TableTopStatus status = TableTopStatus::kEmptyScene;
  Eigen::Vector3f table_normal = Eigen::Vector3f::Zero();  // camera frame, up (unless kNoPlane)
  float table_offset = 0;                                  // normal . p + offset = 0, metres
  double segmentation_ms = 0;                              // plane + clusters, wall clock
};

// Throws kg::ArgumentError for invalid options.
BenchScene MakeBenchScene(const BenchObject& object, const BenchSceneOptions& options);

}  // namespace kg
