#include "runtime/ppf/detector.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "runtime/common/error.h"

namespace kg {

bool DetectorOptions::IsValid(std::string* error) const {
  std::string sub;
  std::ostringstream why;
  if (!scene.IsValid(&sub)) why << "scene: " << sub;
  else if (!vote.IsValid(&sub)) why << "vote: " << sub;
  else if (!(cluster_translation_rel > 0)) why << "cluster_translation_rel must be positive, got " << cluster_translation_rel;
  else if (!(cluster_rotation > 0) || cluster_rotation > M_PI) why << "cluster_rotation must be in (0, pi], got " << cluster_rotation;
  else if (clusters_refined < 1) why << "clusters_refined must be >= 1, got " << clusters_refined;
  else if (icp_iterations < 1) why << "icp_iterations must be >= 1, got " << icp_iterations;
  else if (!(icp_initial_rel > 0) || !(icp_final_rel > 0) || icp_final_rel > icp_initial_rel)
    why << "need 0 < icp_final_rel <= icp_initial_rel, got " << icp_final_rel << " and " << icp_initial_rel;
  else if (icp_max_points < 12) why << "icp_max_points must be >= 12, got " << icp_max_points;
  else if (!(inlier_distance_rel > 0)) why << "inlier_distance_rel must be positive, got " << inlier_distance_rel;
  else if (min_score < 0 || min_score > 1) why << "min_score must be in [0, 1], got " << min_score;
  else if (!(nms_distance_rel > 0)) why << "nms_distance_rel must be positive, got " << nms_distance_rel;
  else if (max_detections < 1) why << "max_detections must be >= 1, got " << max_detections;
  if (why.tellp() == 0) return true;
  if (error) *error = why.str();
  return false;
}

namespace {

using Clock = std::chrono::steady_clock;
double Ms(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

}  // namespace

Detector::Detector(std::vector<std::shared_ptr<const PpfModel>> models, DetectorOptions options)
    : models_(std::move(models)), options_(std::move(options)) {
  KG_CHECK_ARG(!models_.empty(), "models must not be empty");
  std::string why;
  KG_CHECK_ARG(options_.IsValid(&why), "options: ", why);
  for (std::size_t m = 0; m < models_.size(); ++m) {
    KG_CHECK_ARG(models_[m] != nullptr, "models[", m, "] is null");
    const Eigen::Matrix3Xf& p = models_[m]->points();
    const Eigen::Vector3f centre = 0.5f * (p.rowwise().minCoeff() + p.rowwise().maxCoeff());
    centres_O_.push_back(centre);
    radii_.push_back((p.colwise() - centre).colwise().norm().maxCoeff());
  }
}

DetectionResult Detector::Detect(const PointCloud& cloud, const std::vector<int>* indices,
                                 DetectorWorkspace& ws) const {
  const auto t0 = Clock::now();
  const ScenePrepSummary prep = PrepareSceneSurflets(cloud, indices, options_.scene, ws.prep, &ws.scene);
  const auto t1 = Clock::now();
  DetectionResult result = Detect(ws.scene, ws);
  result.scene = prep;
  result.timings.prepare_ms = Ms(t0, t1);
  return result;
}

DetectionResult Detector::Detect(const SceneSurflets& scene, DetectorWorkspace& ws) const {
  DetectionResult result;
  result.scene.input_points = result.scene.kept_points = scene.size();
  ws.candidates.clear();
  if (scene.size() < 3) return result;
  const auto t0 = Clock::now();
  ws.scene_points.resize(3, scene.size());
  for (int i = 0; i < scene.size(); ++i) ws.scene_points.col(i) = scene.point(i);
  ws.scene_tree = KdTree3f(ws.scene_points);
  result.timings.refine_ms += Ms(t0, Clock::now());
  for (int m = 0; m < static_cast<int>(models_.size()); ++m) DetectModel(m, scene, ws, &result);

  std::stable_sort(ws.candidates.begin(), ws.candidates.end(),
                   [](const Detection& a, const Detection& b) { return a.score > b.score; });
  for (const Detection& c : ws.candidates) {
    if (c.score < options_.min_score) break;
    if (static_cast<int>(result.detections.size()) >= options_.max_detections) break;
    const Eigen::Vector3d centre = c.X_SO * centres_O_[c.model_index].cast<double>();
    bool overlaps = false;
    for (const Detection& d : result.detections) {
      const double gate = options_.nms_distance_rel *
                          std::min(models_[c.model_index]->diameter(), models_[d.model_index]->diameter());
      if ((centre - d.X_SO * centres_O_[d.model_index].cast<double>()).norm() < gate) {
        overlaps = true;
        break;
      }
    }
    if (!overlaps) result.detections.push_back(c);
  }
  return result;
}

void Detector::DetectModel(int m, const SceneSurflets& scene, DetectorWorkspace& ws,
                           DetectionResult* result) const {
  const PpfModel& model = *models_[m];
  const double diameter = model.diameter();
  const auto t0 = Clock::now();
  ws.hypotheses.clear();
  const PpfVoteStats vs = VotePoses(model, scene, options_.vote, ws.vote, &ws.hypotheses);
  result->vote.scene_points = vs.scene_points;
  result->vote.reference_points += vs.reference_points;
  result->vote.pairs += vs.pairs;
  result->vote.matches += vs.matches;
  const auto t1 = Clock::now();
  PoseClusteringOptions copt;
  copt.max_translation = options_.cluster_translation_rel * diameter;
  copt.max_rotation = options_.cluster_rotation;
  copt.max_clusters = options_.clusters_refined;
  ClusterPoses(ws.hypotheses, model.symmetry(), copt, &ws.clusters);
  const auto t2 = Clock::now();

  IcpOptions icp;
  icp.max_iterations = options_.icp_iterations;
  icp.initial_distance = options_.icp_initial_rel * diameter;
  icp.final_distance = options_.icp_final_rel * diameter;
  const float search = radii_[m] + static_cast<float>(options_.inlier_distance_rel * diameter);
  for (const PoseCluster& c : ws.clusters) {
    Detection d;
    d.object = model.name();
    d.model_index = m;
    d.X_SO = c.X_SO;
    d.votes = c.votes;
    if (options_.refine) {
      const Eigen::Vector3f centre = (c.X_SO * centres_O_[m].cast<double>()).cast<float>();
      ws.local.clear();
      ws.scene_tree.Radius(centre, search, &ws.local);
      const int count = static_cast<int>(ws.local.size());
      const int stride = std::max(1, (count + options_.icp_max_points - 1) / options_.icp_max_points);
      const int used = (count + stride - 1) / stride;
      ws.icp_points.resize(3, used);
      ws.icp_normals.resize(3, used);
      for (int k = 0; k < used; ++k) {
        const int i = ws.local[k * stride];
        ws.icp_points.col(k) = scene.point(i);
        ws.icp_normals.col(k) = scene.normal(i);
      }
      const IcpResult r = RefinePose(model, ws.icp_points, ws.icp_normals, c.X_SO, icp);
      if (!r.failed) {
        d.X_SO = model.symmetry() == Symmetry::kContinuousZ ? CollapseYaw(r.X_SO) : r.X_SO;
        d.refined = true;
      }
    }
    Score(model, m, scene, ws, &d);
    ws.candidates.push_back(d);
  }
  const auto t3 = Clock::now();
  result->timings.vote_ms += Ms(t0, t1);
  result->timings.cluster_ms += Ms(t1, t2);
  result->timings.refine_ms += Ms(t2, t3);
}

void Detector::Score(const PpfModel& model, int m, const SceneSurflets& scene, DetectorWorkspace& ws,
                     Detection* d) const {
  const float eps = static_cast<float>(options_.inlier_distance_rel * model.diameter());
  const float eps2 = eps * eps;
  const float min_cos = 0.5f;
  const Eigen::Matrix3f R_SO = d->X_SO.linear().cast<float>();
  const Eigen::Vector3f t_SO = d->X_SO.translation().cast<float>();
  const Eigen::Matrix3f R_OS = R_SO.transpose();
  const Eigen::Vector3f t_OS = -(R_OS * t_SO);

  // Fitness: nearby scene surflets lying on the model surface.
  const Eigen::Vector3f centre = R_SO * centres_O_[m] + t_SO;
  ws.local.clear();
  ws.scene_tree.Radius(centre, radii_[m] + eps, &ws.local);
  int explained = 0;
  for (int i : ws.local) {
    const Eigen::Vector3f p_O = R_OS * scene.point(i) + t_OS;
    float d2 = 0;
    const int j = model.refine_tree().Nearest(p_O, eps2, &d2);
    if (j >= 0 && (R_OS * scene.normal(i)).dot(model.refine_normals().col(j)) >= min_cos) ++explained;
  }
  d->fitness = ws.local.empty() ? 0.0 : static_cast<double>(explained) / ws.local.size();

  // Coverage: model surflets facing the viewpoint that have a scene surflet.
  const Eigen::Vector3f& view = options_.scene.viewpoint;
  int facing = 0, confirmed = 0;
  for (Eigen::Index j = 0; j < model.num_surflets(); ++j) {
    const Eigen::Vector3f p_S = R_SO * model.points().col(j) + t_SO;
    const Eigen::Vector3f n_S = R_SO * model.normals().col(j);
    if (n_S.dot(view - p_S) <= 0) continue;
    ++facing;
    float d2 = 0;
    const int i = ws.scene_tree.Nearest(p_S, eps2, &d2);
    if (i >= 0 && scene.normal(i).dot(n_S) >= min_cos) ++confirmed;
  }
  d->coverage = facing > 0 ? static_cast<double>(confirmed) / facing : 0.0;
  d->score = d->fitness * d->coverage;
}

}  // namespace kg
