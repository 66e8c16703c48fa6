#include "runtime/perception/cluster_interpretation.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "runtime/common/error.h"

namespace kg {
namespace {

using Plane = Eigen::Hyperplane<float, 3>;

bool StandsOnTable(const Pose& X_SO, const Plane& table, const InterpretationOptions& options) {
  return AngleBetween(X_SO.linear().col(2), table.normal().cast<double>()) <=
             options.upright_max_tilt &&
         std::abs(table.signedDistance(X_SO.translation().cast<float>())) <=
             options.upright_max_gap;
}

// Height of the model's lowest surface point above the table at pose X_SO.
float LowestPoint(const PpfModel& model, const Pose& X_SO, const Plane& table) {
  const Eigen::Vector3f n_O = X_SO.linear().transpose().cast<float>() * table.normal();
  const Eigen::Matrix3Xf& P = model.refine_points();
  const float lowest = P.cols() > 0 ? (n_O.transpose() * P).minCoeff() : 0.0f;
  return lowest + table.signedDistance(X_SO.translation().cast<float>());
}

// True for a pose upside down on the table: z axis within upright_max_tilt
// of the table's downward normal and the model's lowest point within
// upright_max_gap of the plane (a cup or bowl put down on its rim).
bool RestsOnItsTop(const PpfModel& model, const Pose& X_SO, const Plane& table,
                   const InterpretationOptions& options) {
  return AngleBetween(X_SO.linear().col(2), -table.normal().cast<double>()) <=
             options.upright_max_tilt &&
         std::abs(LowestPoint(model, X_SO, table)) <= options.upright_max_gap;
}

// The pose turned over about the model's centre, refined and scored: for a
// can nearly alike at both ends, standing on its top, whose upright pose the
// votes missed. Empty when the model is not symmetric about z or the best
// pose does not stand on its top.
std::optional<Detection> TurnedOver(const Detector& detector, const Detection& best,
                                    const Plane& table, const InterpretationOptions& options,
                                    DetectorWorkspace& ws) {
  const int m = best.model_index;
  if (detector.models()[m]->symmetry() != Symmetry::kContinuousZ ||
      StandsOnTable(best.X_SO, table, options) ||
      AngleBetween(best.X_SO.linear().col(2), -table.normal().cast<double>()) >
          options.upright_max_tilt) {
    return std::nullopt;
  }
  const Eigen::Vector3d c_O = detector.centre_O(m).cast<double>();
  const Pose turn = MakePose(AxisAngle(Eigen::Vector3d::UnitX(), M_PI), Eigen::Vector3d::Zero());
  const Pose X_OF = Translation(c_O) * turn * Translation(-c_O);
  return detector.Evaluate(m, best.X_SO * X_OF, ws.scene, ws);
}

// True for a model declared symmetric about z whose surface is not quite
// (a mug's handle): its yaw, which the votes leave arbitrary, matters to
// the scene fit.
bool YawMatters(const PpfModel& model) {
  if (model.symmetry() != Symmetry::kContinuousZ) return false;
  const Eigen::Matrix3Xf& P = model.refine_points();
  const double step =
      model.stats().refine_step > 0 ? model.stats().refine_step : model.stats().sampling_step;
  const float far2 = static_cast<float>(4.0 * step * step);
  const Eigen::Matrix3f quarter = AxisAngle(Eigen::Vector3d::UnitZ(), M_PI / 2).cast<float>();
  constexpr Eigen::Index kSamples = 400;
  const Eigen::Index stride = std::max<Eigen::Index>(1, P.cols() / kSamples);
  int tested = 0, off = 0;
  float d2 = 0;
  for (Eigen::Index i = 0; i < P.cols(); i += stride) {
    ++tested;
    off += model.refine_tree().Nearest(quarter * P.col(i), far2, &d2) < 0 ? 1 : 0;
  }
  return off > tested / 100;
}

}  // namespace

bool InterpretationOptions::IsValid(std::string* error) const {
  std::ostringstream why;
  std::string sub;
  if (!(upright_max_tilt >= 0) || !(upright_max_gap >= 0))
    why << "upright_max_tilt and upright_max_gap must not be negative";
  else if (!(upright_score_ratio >= 0 && upright_score_ratio <= 1))
    why << "upright_score_ratio must be in [0, 1], got " << upright_score_ratio;
  else if (yaw_steps < 1)
    why << "yaw_steps must be >= 1, got " << yaw_steps;
  else if (!(min_score >= 0 && min_score <= 1))
    why << "min_score must be in [0, 1], got " << min_score;
  else if (!verification.IsValid(&sub))
    why << "verification: " << sub;
  if (why.tellp() == 0) return true;
  if (error) *error = why.str();
  return false;
}

ClusterInterpretation InterpretCluster(const Detector& detector, const DetectionResult& hypotheses,
                                       const PointCloud& cloud, const std::vector<int>& cluster,
                                       const Eigen::Vector3f& viewpoint,
                                       const std::optional<Plane>& table,
                                       const InterpretationOptions& options,
                                       DetectorWorkspace& ws) {
  std::string why;
  KG_CHECK_ARG(options.IsValid(&why), "InterpretationOptions: ", why);
  KG_CHECK_ARG(!cluster.empty(), "InterpretCluster: empty cluster");
  ClusterInterpretation out;
  out.object = kUnknownObject;
  if (hypotheses.detections.empty()) return out;
  out.has_candidate = true;

  double reach = 0;
  for (const auto& m : detector.models()) reach = std::max(reach, m->diameter());
  const SceneFitter scene(cloud, cluster, viewpoint, table, reach);

  const int models = static_cast<int>(detector.models().size());
  std::vector<std::vector<const Detection*>> by_model(static_cast<std::size_t>(models));
  for (const Detection& d : hypotheses.detections) by_model[d.model_index].push_back(&d);
  struct Candidate {
    Detection detection;
    bool turned_over = false;
    bool snapped = false;
    Pose X_SO;
    SceneFit fit;
  };
  bool first = true;
  for (int m = 0; m < models; ++m) {
    if (by_model[m].empty()) continue;
    const PpfModel& model = *detector.models()[m];
    const bool yaw_matters = options.yaw_steps > 1 && YawMatters(model);
    std::vector<Candidate> candidates;
    for (const Detection* h : by_model[m]) candidates.push_back({*h, false, false, {}, {}});
    if (table) {
      if (std::optional<Detection> t =
              TurnedOver(detector, *by_model[m].front(), *table, options, ws)) {
        candidates.push_back({*t, true, false, {}, {}});
      }
    }
    const Candidate* best = nullptr;
    const Candidate* best_standing = nullptr;
    for (Candidate& c : candidates) {
      c.X_SO = c.detection.X_SO;
      if (table && options.snap_to_table) {
        const Eigen::Vector3d n = table->normal().cast<double>().normalized();
        const Eigen::Vector3d p = c.X_SO.translation();
        if (StandsOnTable(c.X_SO, *table, options)) {
          c.X_SO = MakePose(FrameFromZ(n, c.X_SO.linear().col(0)),
                            p - static_cast<double>(table->signedDistance(p.cast<float>())) * n);
          c.snapped = true;
        } else if (RestsOnItsTop(model, c.X_SO, *table, options)) {
          c.X_SO = MakePose(FrameFromZ(-n, c.X_SO.linear().col(0)), p);
          c.X_SO.translation() -= static_cast<double>(LowestPoint(model, c.X_SO, *table)) * n;
          c.snapped = true;
        }
      }
      c.fit = scene.Verify(model, c.X_SO, options.verification);
      for (int k = 1; yaw_matters && k < options.yaw_steps; ++k) {
        const Pose X_yaw = c.X_SO * MakePose(AxisAngle(Eigen::Vector3d::UnitZ(),
                                                       2.0 * M_PI * k / options.yaw_steps),
                                             Eigen::Vector3d::Zero());
        const SceneFit w = scene.Verify(model, X_yaw, options.verification);
        if (w.score > c.fit.score) {
          c.fit = w;
          c.X_SO = X_yaw;
        }
      }
      if (!best || c.fit.score > best->fit.score) best = &c;
      if (table && StandsOnTable(c.X_SO, *table, options) &&
          (!best_standing || c.fit.score > best_standing->fit.score)) {
        best_standing = &c;
      }
    }
    // The upright prior: a standing candidate that fits nearly as well wins.
    const Candidate& chosen =
        best_standing && best_standing->fit.score >= options.upright_score_ratio * best->fit.score
            ? *best_standing
            : *best;
    if (first || chosen.fit.score > out.verification.score) {
      first = false;
      out.candidate = chosen.detection.object;
      out.model = m;
      out.X_SO = chosen.X_SO;
      out.X_SO_detected = chosen.detection.X_SO;
      out.detector_score = chosen.detection.score;
      out.snapped = chosen.snapped;
      out.turned_over = chosen.turned_over;
      out.verification = chosen.fit;
    }
  }
  out.known = out.verification.score >= options.min_score;
  if (out.known) out.object = out.candidate;
  return out;
}

}  // namespace kg
