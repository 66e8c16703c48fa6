#include "runtime/pipeline/scene_perception.h"

#include <algorithm>
#include <chrono>

#include "runtime/common/error.h"

namespace kg {
namespace {

double MsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

bool ScenePerceptionOptions::IsValid(std::string* error) const {
  std::string why;
  if (!segmentation.IsValid(&why)) {
    if (error) *error = "segmentation: " + why;
    return false;
  }
  if (!detection.IsValid(&why)) {
    if (error) *error = "detection: " + why;
    return false;
  }
  if (!interpretation.IsValid(&why)) {
    if (error) *error = "interpretation: " + why;
    return false;
  }
  if (max_obstacle_points < 0) {
    if (error) *error = "max_obstacle_points must not be negative";
    return false;
  }
  return true;
}

ScenePerceiver::ScenePerceiver(const ModelLibrary& library, ScenePerceptionOptions options)
    : options_(std::move(options)),
      segmenter_(options_.segmentation),
      detector_(
          [&] {
            KG_CHECK_ARG(!library.empty(), "the model library is empty");
            return library.PpfModels();
          }(),
          [&] {
            // One cluster is one object: keep every hypothesis of the
            // cluster so that the upright prior and verification choose.
            DetectorOptions o = options_.detection;
            o.suppress_overlaps = false;
            return o;
          }()) {
  std::string why;
  KG_CHECK_ARG(options_.IsValid(&why), "invalid ScenePerceptionOptions: ", why);
}

ScenePerception ScenePerceiver::Perceive(const PointCloud& cloud_C, const Pose& X_WC) {
  ScenePerception out;
  auto t0 = std::chrono::steady_clock::now();
  const TableTopResult seg = segmenter_.Segment(cloud_C);
  out.segmentation_ms = MsSince(t0);
  out.table_status = seg.status;
  out.valid_points = seg.valid_points;
  if (seg.status == TableTopStatus::kNoPlane) return out;
  const Eigen::Vector3d n_C = seg.normal.cast<double>();
  const Eigen::Vector3d n_W = X_WC.linear() * n_C;
  // A point on the plane in C (the foot of the origin), mapped to W.
  const Eigen::Vector3d p_W = X_WC * (-static_cast<double>(seg.offset) * n_C);
  out.table_W = TablePlane(n_W, p_W);
  out.clusters = seg.clusters;

  t0 = std::chrono::steady_clock::now();
  const Eigen::Hyperplane<float, 3> table_C(seg.normal, seg.offset);
  const Eigen::Vector3f viewpoint_C = Eigen::Vector3f::Zero();
  for (size_t c = 0; c < out.clusters.size(); ++c) {
    const DetectionResult r = detector_.Detect(cloud_C, &out.clusters[c], workspace_);
    const ClusterInterpretation ci =
        InterpretCluster(detector_, r, cloud_C, out.clusters[c], viewpoint_C, table_C,
                         options_.interpretation, workspace_);
    if (!ci.has_candidate) continue;
    if (!ci.known) {
      out.unknown_clusters.push_back(static_cast<int>(c));
      continue;
    }
    ObjectDetection od;
    od.cluster = static_cast<int>(c);
    od.model = ci.model;
    od.object = ci.object;
    od.X_WO = X_WC * ci.X_SO;
    od.X_WO_detected = X_WC * ci.X_SO_detected;
    od.score = ci.verification.score;
    od.detector_score = ci.detector_score;
    od.snapped = ci.snapped;
    od.turned_over = ci.turned_over;
    out.detections.push_back(od);
  }
  out.detection_ms = MsSince(t0);
  std::stable_sort(
      out.detections.begin(), out.detections.end(),
      [](const ObjectDetection& a, const ObjectDetection& b) { return a.score > b.score; });
  return out;
}

Eigen::Matrix3Xf ScenePerceiver::ObstaclePoints(const PointCloud& cloud_C, const Pose& X_WC,
                                                const ScenePerception& p, int cluster) const {
  size_t total = 0;
  for (size_t c = 0; c < p.clusters.size(); ++c) {
    if (static_cast<int>(c) != cluster) total += p.clusters[c].size();
  }
  const size_t budget = static_cast<size_t>(options_.max_obstacle_points);
  const size_t stride = total > budget && budget > 0 ? (total + budget - 1) / budget : 1;
  std::vector<Eigen::Vector3f> kept;
  size_t k = 0;
  for (size_t c = 0; c < p.clusters.size(); ++c) {
    if (static_cast<int>(c) == cluster) continue;
    for (const int i : p.clusters[c]) {
      if (k++ % stride == 0 && budget > 0) kept.push_back(cloud_C.points.col(i));
    }
  }
  const Eigen::Matrix3f R = X_WC.linear().cast<float>();
  const Eigen::Vector3f t = X_WC.translation().cast<float>();
  Eigen::Matrix3Xf out(3, static_cast<Eigen::Index>(kept.size()));
  for (size_t i = 0; i < kept.size(); ++i) out.col(static_cast<Eigen::Index>(i)) = R * kept[i] + t;
  return out;
}

}  // namespace kg
