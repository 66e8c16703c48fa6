#pragma once
// Perception of one camera frame: table-top segmentation, then PPF
// detection against every model of the library in each cluster, then (for
// objects standing on the table) the detected pose snapped onto the table:
// the object's z axis along the table normal and its bottom on the plane.
// Everything is returned in the world frame (X_WC from the camera).
//
// Upright prior (beyond the paper): kitchenware stands on the table, so of a
// cluster's hypotheses (one cluster is one object: the detector's
// overlap suppression is off for perception) the best one that stands
// upright on the table wins when it scores at least upright_score_ratio of
// the best hypothesis; otherwise the best. This settles the pose flips that
// PPF scores alike, such as a can seen upside down. When no hypothesis
// stands and the best one of an object symmetric about z stands on its
// top, that pose turned over about the model's centre is refined and scored
// (Detector::Evaluate) and wins on the same terms: the votes may not have
// proposed the upright pose at all.

#include <string>
#include <vector>

#include "runtime/geometry/point_cloud.h"
#include "runtime/pipeline/grasp_selector.h"
#include "runtime/pipeline/model_library.h"
#include "runtime/ppf/detector.h"
#include "runtime/segmentation/table_top_segmenter.h"

namespace kg {

struct ScenePerceptionOptions {
  TableTopOptions
      segmentation;           // RANSAC plane and Euclidean clusters (viewpoint: the camera origin)
  DetectorOptions detection;  // |S| budget, |Rs| = 5%, ICP, scoring
  bool snap_to_table =
      true;  // stand detections whose axis is within snap_max_tilt of the normal upright on it
  double snap_max_tilt = 0.26;  // radians (15 deg)
  double snap_max_gap = 0.02;   // metres: and whose bottom is within this of the plane
  double upright_score_ratio =
      0.8;  // upright prior: an upright hypothesis scoring this fraction of
            // the best wins (1: always the best; 0: upright whenever one is)
  int max_obstacle_points =
      3000;  // points of the other clusters kept for the clutter check (strided)

  bool IsValid(std::string* error) const;
};

// The best detection of one cluster.
struct ObjectDetection {
  int cluster = -1;    // index into ScenePerception::clusters
  int model = -1;      // index into the model library
  std::string object;  // model name
  Pose X_WO;           // object pose in W (snapped when `snapped`)
  Pose X_WO_detected;  // the detector's pose in W, before snapping
  double score = 0;    // detector score in [0, 1]
  bool snapped = false;
  bool turned_over = false;  // the upright prior turned the detector's best pose over
};

struct ScenePerception {
  TableTopStatus table_status = TableTopStatus::kEmptyScene;
  TablePlane table_W;                       // n up, world frame (valid unless kNoPlane)
  std::vector<std::vector<int>> clusters;   // indices into the captured cloud, largest first
  std::vector<ObjectDetection> detections;  // at most one per cluster, best score first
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
