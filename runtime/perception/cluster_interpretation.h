#pragma once
// What one table-top cluster is: the one decision that `kgrasp detect`
// (runtime/perception/cloud_detection) and the grasping pipeline
// (runtime/pipeline/scene_perception) share. One cluster is one object.
//
// 1. Per model, every hypothesis of the detector is a candidate, and when the
//    best one of a model symmetric about z stands on its top (a can nearly
//    alike at both ends), that pose turned over about the model's centre,
//    refined and scored (Detector::Evaluate): the votes may have missed the
//    upright pose.
// 2. A candidate that stands (z axis within upright_max_tilt of the table
//    normal, bottom within upright_max_gap of the plane) is snapped onto the
//    table (z along the normal, bottom on the plane; the detected x axis kept
//    as far as it can be).
// 3. Each candidate is verified (scene_fit.h). A model declared symmetric
//    about z whose surface is not quite (a mug's handle) is verified at
//    yaw_steps yaws about its axis, the best kept: the votes leave its yaw
//    arbitrary. Upright prior (beyond the paper): kitchenware stands on the
//    table, so the model's best standing candidate wins when it scores at
//    least upright_score_ratio of the model's best candidate.
// 4. The models compete on the verification score, which means the same for
//    every model. Below min_score, or failing the size gate, the cluster is
//    "unknown".
// Without a table there is no prior and no snapping; verification still runs.

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "runtime/geometry/point_cloud.h"
#include "runtime/perception/scene_fit.h"
#include "runtime/ppf/detector.h"

namespace kg {

inline constexpr const char* kUnknownObject = "unknown";

struct InterpretationOptions {
  double upright_max_tilt = 0.26;    // radians (15 deg)
  double upright_max_gap = 0.02;     // metres
  double upright_score_ratio = 0.8;  // 1: always the model's best; 0: upright whenever one is
  bool snap_to_table = true;
  int yaw_steps = 8;  // yaws tried for a nearly symmetric model (1: the detector's only)
  SceneFitOptions verification;
  // SceneFit score a candidate needs to be named; calibrated with
  // `kgrasp bench verify` (simulated scenes of the shipped objects against
  // procedural variants the models do not know).
  double min_score = 0.55;
  bool IsValid(std::string* error) const;
};

struct ClusterInterpretation {
  bool has_candidate = false;  // the detector proposed at least one pose
  bool known = false;          // the best candidate passed verification
  std::string object;          // its model's name when known, else kUnknownObject
  std::string candidate;       // the best candidate's model name (also when unknown)
  int model = -1;              // the best candidate's model index
  Pose X_SO;                   // its pose, cloud frame (snapped when `snapped`)
  Pose X_SO_detected;          // the detector's pose, before snapping
  double detector_score = 0;   // the detector's score of that pose
  bool snapped = false;
  bool turned_over = false;  // the upright prior turned the detector's best pose over
  SceneFit verification;
};

// `hypotheses` is the result of detector.Detect on the cluster with the same
// workspace `ws` (its scene is reused to evaluate turned-over poses); its
// detections must be unsuppressed (DetectorOptions::suppress_overlaps false)
// so that every model's hypotheses are there. `table` is the plane in the
// cloud frame with its normal up, when there is one. Throws
// kg::ArgumentError for invalid options or an empty cluster.
ClusterInterpretation InterpretCluster(const Detector& detector, const DetectionResult& hypotheses,
                                       const PointCloud& cloud, const std::vector<int>& cluster,
                                       const Eigen::Vector3f& viewpoint,
                                       const std::optional<Eigen::Hyperplane<float, 3>>& table,
                                       const InterpretationOptions& options, DetectorWorkspace& ws);

}  // namespace kg
