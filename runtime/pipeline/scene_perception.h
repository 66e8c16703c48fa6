#pragma once
// Perception of one camera frame: table-top segmentation, then PPF
// detection against every model of the library in each cluster, then the
// decision `kgrasp detect` makes too (runtime/perception/
// cluster_interpretation.h): per model the upright prior and the turned-over
// check, snapping onto the table, verification, and the models competing on
// the verification score; a cluster no model explains is unknown and is not
// a target (its points stay obstacles). Everything is returned in the world
// frame (X_WC from the camera).

#include <string>
#include <vector>

#include "runtime/geometry/point_cloud.h"
#include "runtime/perception/cluster_interpretation.h"
#include "runtime/pipeline/grasp_selector.h"
#include "runtime/pipeline/model_library.h"
#include "runtime/ppf/detector.h"
#include "runtime/segmentation/table_top_segmenter.h"

namespace kg {

struct ScenePerceptionOptions {
  TableTopOptions
      segmentation;           // RANSAC plane and Euclidean clusters (viewpoint: the camera origin)
  DetectorOptions detection;  // |S| budget, |Rs| = 5%, ICP, scoring
  InterpretationOptions interpretation;  // upright prior, snapping, verification, "unknown"
  int max_obstacle_points =
      3000;  // points of the other clusters kept for the clutter check (strided)

  bool IsValid(std::string* error) const;
};

// The best detection of one cluster.
struct ObjectDetection {
  int cluster = -1;           // index into ScenePerception::clusters
  int model = -1;             // index into the model library
  std::string object;         // model name
  Pose X_WO;                  // object pose in W (snapped when `snapped`)
  Pose X_WO_detected;         // the detector's pose in W, before snapping
  double score = 0;           // verification score in [0, 1] (the models compete on it)
  double detector_score = 0;  // the detector's score of the pose
  bool snapped = false;
  bool turned_over = false;  // the upright prior turned the detector's best pose over
};

struct ScenePerception {
  TableTopStatus table_status = TableTopStatus::kEmptyScene;
  TablePlane table_W;                       // n up, world frame (valid unless kNoPlane)
  std::vector<std::vector<int>> clusters;   // indices into the captured cloud, largest first
  std::vector<ObjectDetection> detections;  // at most one per cluster, best score first; known
                                            // objects only
  std::vector<int> unknown_clusters;        // clusters with a candidate that failed verification
  int valid_points = 0;                     // finite points in the frame
  double segmentation_ms = 0;               // wall clock
  double detection_ms = 0;                  // wall clock, all clusters (scene preparation included)
};

class ScenePerceiver {
 public:
  // Throws kg::ArgumentError for an empty library or invalid options.
  ScenePerceiver(const ModelLibrary& library, ScenePerceptionOptions options = {});

  // Perceives the organised camera-frame cloud `cloud_C` taken from X_WC.
  ScenePerception Perceive(const PointCloud& cloud_C, const Pose& X_WC);
  // Allocates the segmentation buffers for frames of `points` points ahead
  // of the first frame (TableTopSegmenter::Reserve).
  void Reserve(int points) { segmenter_.Reserve(points); }

  // The points of every cluster except `cluster`, in W, at most
  // options.max_obstacle_points (evenly strided): what the grasp must avoid.
  Eigen::Matrix3Xf ObstaclePoints(const PointCloud& cloud_C, const Pose& X_WC,
                                  const ScenePerception& p, int cluster) const;

  const ScenePerceptionOptions& options() const { return options_; }
  const Detector& detector() const { return detector_; }

 private:
  ScenePerceptionOptions options_;
  TableTopSegmenter segmenter_;
  Detector detector_;
  DetectorWorkspace workspace_;
};

}  // namespace kg
