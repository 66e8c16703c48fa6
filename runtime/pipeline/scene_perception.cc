#include "runtime/pipeline/scene_perception.h"

#include <algorithm>
#include <chrono>

#include "runtime/common/error.h"

namespace kg {
namespace {

double MsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// The object's z axis within snap_max_tilt of the table's normal and its
// origin (the bottom) within snap_max_gap of the plane.
bool StandsOnTable(const Pose& X_WO, const TablePlane& table_W,
                   const ScenePerceptionOptions& options) {
  return AngleBetween(X_WO.linear().col(2), table_W.normal()) <= options.snap_max_tilt &&
         std::abs(table_W.signedDistance(X_WO.translation())) <= options.snap_max_gap;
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
  if (!(snap_max_tilt >= 0.0) || !(snap_max_gap >= 0.0) || max_obstacle_points < 0) {
    if (error) *error = "snap_max_tilt, snap_max_gap and max_obstacle_points must not be negative";
    return false;
  }
  if (!(upright_score_ratio >= 0.0 && upright_score_ratio <= 1.0)) {
    if (error) *error = "upright_score_ratio must be in [0, 1]";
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
            // cluster so the upright prior can choose.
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
  for (size_t c = 0; c < out.clusters.size(); ++c) {
    const DetectionResult r = detector_.Detect(cloud_C, &out.clusters[c], workspace_);
    if (r.detections.empty()) continue;
    // The best hypothesis, or the best upright one if it scores well enough.
    const double good_enough = options_.upright_score_ratio * r.detections.front().score;
    const Detection* chosen = &r.detections.front();
    for (const Detection& h : r.detections) {
      if (h.score < good_enough) break;
      if (StandsOnTable(X_WC * h.X_SO, out.table_W, options_)) {
        chosen = &h;
        break;
      }
    }
    // An object symmetric about z standing on its top (a can, nearly alike
    // at both ends) whose upright pose the votes missed: turned over about
    // its centre and refined, it wins if it stands and scores well enough.
    Detection flipped;
    if (!StandsOnTable(X_WC * chosen->X_SO, out.table_W, options_) &&
        detector_.models()[chosen->model_index]->symmetry() == Symmetry::kContinuousZ &&
        AngleBetween((X_WC * chosen->X_SO).linear().col(2), -out.table_W.normal()) <=
            options_.snap_max_tilt) {
      const Eigen::Vector3d c_O = detector_.centre_O(chosen->model_index).cast<double>();
      const Pose turn =
          MakePose(AxisAngle(Eigen::Vector3d::UnitX(), M_PI), Eigen::Vector3d::Zero());
      const Pose X_OF = Translation(c_O) * turn * Translation(-c_O);
      flipped = detector_.Evaluate(chosen->model_index, chosen->X_SO * X_OF, workspace_.scene,
                                   workspace_);
      if (flipped.score >= good_enough &&
          StandsOnTable(X_WC * flipped.X_SO, out.table_W, options_)) {
        chosen = &flipped;
      }
    }
    const Detection& d = *chosen;
    ObjectDetection od;
    od.cluster = static_cast<int>(c);
    od.model = d.model_index;
    od.object = d.object;
    od.X_WO_detected = X_WC * d.X_SO;
    od.X_WO = od.X_WO_detected;
    od.score = d.score;
    od.turned_over = chosen == &flipped;
    if (options_.snap_to_table && StandsOnTable(od.X_WO, out.table_W, options_)) {
      // Keep the detected x axis as far as the new z allows; origin onto the plane.
      const Eigen::Matrix3d R = FrameFromZ(n_W.normalized(), od.X_WO.linear().col(0));
      od.X_WO = MakePose(R, out.table_W.projection(od.X_WO.translation()));
      od.snapped = true;
    }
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
