#pragma once
// The pose detector: for one scene (a table-top cluster or a whole cloud)
// and several PPF models, prepares the scene surflets once, votes and
// clusters per model, refines the best clusters with point-to-plane ICP,
// scores them, and returns non-overlapping detections, best first.
//
//   Detector detector(models, options);     // models: shared_ptr<const PpfModel>
//   DetectorWorkspace ws;                   // reuse across frames
//   DetectionResult r = detector.Detect(cloud_C, &cluster_indices, ws);
//   if (!r.detections.empty()) use(r.detections[0].object, r.detections[0].X_SO);
//
// Poses are in the frame of the input cloud (S): pass a camera-frame cloud
// to get X_CO, a world-frame cloud to get X_WO (set scene.viewpoint to the
// camera origin in that frame).

#include <memory>
#include <string>
#include <vector>

#include "runtime/geometry/point_cloud.h"
#include "runtime/geometry/pose.h"
#include "runtime/ppf/point_to_plane_icp.h"
#include "runtime/ppf/pose_clustering.h"
#include "runtime/ppf/ppf_matcher.h"
#include "runtime/ppf/ppf_model.h"
#include "runtime/ppf/scene_surflets.h"

namespace kg {

struct DetectorOptions {
  ScenePrepOptions scene;            // |S| budget (default 5000), normals, viewpoint
  double scene_sampling_rel = 0.04;  // scene voxel step, x the smallest diameter of the models
                                     // tried (0: keep scene.sampling_step); Drost subsamples like
                                     // the model
  // Size gate: a model is tried only when the scene's extent (a lower bound
  // on its largest point distance) is at most size_gate_rel x the model's
  // diameter + size_gate_margin: a 26 cm plate is not matched against a mug.
  // When no model passes (a cluster of two objects), every model is tried.
  double size_gate_rel = 1.25;     // 0: every model, whatever the scene's size
  double size_gate_margin = 0.01;  // metres, for depth noise at the cluster's edges
  PpfVoteOptions vote;  // |Rs| = 5% of |S|, peaks, seed; its threads also score and refine
                        // the clusters (the detections do not depend on them)
  double cluster_translation_rel = 0.1;  // pose clustering gate, x model diameter
  double cluster_rotation = 0.26;        // pose clustering gate, radians (15 deg)
  int clusters_scored = 4;   // best clusters (by votes) per model scored at their vote pose
  int clusters_refined = 2;  // of those, the best (by score) are refined by ICP, scored again
                             // and kept; the others are dropped
  bool refine = true;        // false: keep every scored cluster at its vote pose
  int icp_iterations = 6;
  double icp_initial_rel = 0.1;       // ICP gate at the first iteration, x diameter
  double icp_final_rel = 0.025;       // ICP gate at the last iteration, x diameter
  int icp_max_points = 400;           // scene points ICP uses (evenly strided; 200 left the wine
                                      // glass ~10 mm off on 3 of 20 bench scenes)
  int score_points = 200;             // points each score term tests (evenly strided)
  double inlier_distance_rel = 0.03;  // score: scene/model points this close agree, x diameter
  double min_score = 0.15;            // detections below are dropped
  bool suppress_overlaps = true;      // non-maximum suppression: of candidates whose centres are
  double nms_distance_rel =
      0.5;  // closer than this x the smaller diameter only the best is kept
            // (false: every candidate, e.g. one cluster known to be one object)
  int max_detections = 8;
  bool IsValid(std::string* error) const;
};

struct Detection {
  std::string object;    // model name
  int model_index = -1;  // index into the detector's models
  Pose X_SO;             // object pose in the frame of the input cloud
  double score = 0;      // fitness x coverage, in [0, 1]
  double fitness = 0;    // fraction of the nearby scene surflets the model explains
  double coverage =
      0;  // fraction of the model surflets the viewpoint would see that the scene confirms
  double votes = 0;      // votes of the pose cluster
  bool refined = false;  // ICP ran and converged or reached its iteration limit
};

// Milliseconds of CPU time of the calling thread per stage of one Detect
// call (the cost on one core, whatever else the machine runs).
struct DetectionTimings {
  double prepare_ms = 0;  // subsampling and normals
  double vote_ms = 0;     // pair features, hash lookups, votes, peaks
  double cluster_ms = 0;  // yaw collapse and pose clustering
  double refine_ms = 0;   // ICP and scoring
  // vote + cluster + refine: the detection proper, scene surflets given.
  double detection_ms() const { return vote_ms + cluster_ms + refine_ms; }
};

struct DetectionResult {
  std::vector<Detection> detections;  // best first, non-overlapping, score >= min_score
  DetectionTimings timings;
  ScenePrepSummary scene;   // |S| and how it was obtained
  PpfVoteStats vote;        // summed over models
  double scene_extent = 0;  // metres, the size gate's measure of the input points
  int models_tried = 0;     // models that passed the size gate
};

// The buffers of one thread scoring and refining candidates.
struct DetectorScratch {
  std::vector<int> local;                    // scene surflets near a candidate
  std::vector<float> zbuffer;                // coverage: coarse depth image of a candidate
  Eigen::Matrix3Xf icp_points, icp_normals;  // (3 x icp_max_points at most) ICP's scene points
};

// Every buffer a Detect call needs; reuse one per calling thread (the
// helper threads of vote.threads have their own parts in it).
struct DetectorWorkspace {
  ScenePrepWorkspace prep;
  SceneSurflets scene;
  PpfVoteWorkspace vote;
  std::vector<PoseHypothesis> hypotheses;
  std::vector<PoseCluster> clusters;
  std::vector<Detection> scored;  // one model's clusters, scored at their vote poses
  std::vector<Detection> candidates;
  std::vector<int> finite;               // the finite input points (size gate)
  Eigen::Matrix3Xf scene_points;         // (3 x |S|)
  Eigen::Matrix3Xf scene_normals;        // (3 x |S|)
  std::vector<DetectorScratch> scratch;  // (threads) scoring and refinement buffers
  KdTree3f scene_tree;
};

class Detector {
 public:
  // Throws kg::ArgumentError for no models, a null model or invalid options.
  Detector(std::vector<std::shared_ptr<const PpfModel>> models, DetectorOptions options = {});

  // Detects in the points of `cloud` listed in `indices` (all when null).
  DetectionResult Detect(const PointCloud& cloud, const std::vector<int>* indices,
                         DetectorWorkspace& ws) const;
  // Detects in already prepared scene surflets (ws.scene is not used).
  DetectionResult Detect(const SceneSurflets& scene, DetectorWorkspace& ws) const;

  // Scores the pose X_SO of model `m`, refined by ICP when
  // options().refine, against `scene`, as the detections are: for a pose
  // the votes did not propose (perception's flip check). `scene` and `ws`
  // must be those of the last Detect call (its scene k-d tree is reused;
  // after the cloud overload the scene is ws.scene). Throws
  // kg::ArgumentError for `m` out of range.
  Detection Evaluate(int m, const Pose& X_SO, const SceneSurflets& scene,
                     DetectorWorkspace& ws) const;

  const std::vector<std::shared_ptr<const PpfModel>>& models() const { return models_; }
  // Bounding-box centre of model m's surflets, object frame, metres.
  const Eigen::Vector3f& centre_O(int m) const { return centres_O_[m]; }
  const DetectorOptions& options() const { return options_; }

 private:
  // Indices of the models that pass the size gate for a scene of `extent` metres.
  std::vector<int> ModelsFor(double extent) const;
  DetectionResult DetectWith(const std::vector<int>& models, const SceneSurflets& scene,
                             DetectorWorkspace& ws) const;
  void DetectModel(int m, const SceneSurflets& scene, DetectorWorkspace& ws,
                   DetectionResult* result) const;
  // True when the centre of candidate `c` is within the suppression gate of a kept detection's.
  bool OverlapsKept(const Detection& c, const std::vector<Detection>& kept) const;
  // Scores d->X_SO against `scene` (whose k-d tree is `tree`); thread-safe
  // with a scratch per thread.
  void Score(const PpfModel& model, int m, const SceneSurflets& scene, const KdTree3f& tree,
             DetectorScratch& s, Detection* d) const;
  // Point-to-plane ICP from d->X_SO on the scene surflets near it; on
  // convergence (or the iteration limit) the pose is replaced and scored again.
  void Refine(const PpfModel& model, int m, const SceneSurflets& scene, const KdTree3f& tree,
              DetectorScratch& s, Detection* d) const;

  std::vector<std::shared_ptr<const PpfModel>> models_;
  DetectorOptions options_;
  std::vector<Eigen::Vector3f>
      centres_O_;             // (models) bounding-box centre of each model, object frame
  std::vector<float> radii_;  // (models) largest surflet distance from that centre, metres
};

}  // namespace kg
