#include "runtime/ppf/detector.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>
#include <thread>

#include "runtime/common/cpu_clock.h"
#include "runtime/common/error.h"

namespace kg {

bool DetectorOptions::IsValid(std::string* error) const {
  std::string sub;
  std::ostringstream why;
  if (!scene.IsValid(&sub))
    why << "scene: " << sub;
  else if (!(scene_sampling_rel >= 0))
    why << "scene_sampling_rel must be >= 0, got " << scene_sampling_rel;
  else if (!vote.IsValid(&sub))
    why << "vote: " << sub;
  else if (!(cluster_translation_rel > 0))
    why << "cluster_translation_rel must be positive, got " << cluster_translation_rel;
  else if (!(cluster_rotation > 0) || cluster_rotation > M_PI)
    why << "cluster_rotation must be in (0, pi], got " << cluster_rotation;
  else if (clusters_scored < 1)
    why << "clusters_scored must be >= 1, got " << clusters_scored;
  else if (clusters_refined < 1 || clusters_refined > clusters_scored)
    why << "clusters_refined must be in [1, clusters_scored], got " << clusters_refined;
  else if (icp_iterations < 1)
    why << "icp_iterations must be >= 1, got " << icp_iterations;
  else if (!(icp_initial_rel > 0) || !(icp_final_rel > 0) || icp_final_rel > icp_initial_rel)
    why << "need 0 < icp_final_rel <= icp_initial_rel, got " << icp_final_rel << " and "
        << icp_initial_rel;
  else if (icp_max_points < 12)
    why << "icp_max_points must be >= 12, got " << icp_max_points;
  else if (score_points < 10)
    why << "score_points must be >= 10, got " << score_points;
  else if (!(inlier_distance_rel > 0))
    why << "inlier_distance_rel must be positive, got " << inlier_distance_rel;
  else if (min_score < 0 || min_score > 1)
    why << "min_score must be in [0, 1], got " << min_score;
  else if (!(nms_distance_rel > 0))
    why << "nms_distance_rel must be positive, got " << nms_distance_rel;
  else if (max_detections < 1)
    why << "max_detections must be >= 1, got " << max_detections;
  else if (!(size_gate_rel >= 0) || !(size_gate_margin >= 0))
    why << "size_gate_rel and size_gate_margin must be >= 0, got " << size_gate_rel << " and "
        << size_gate_margin;
  if (why.tellp() == 0) return true;
  if (error) *error = why.str();
  return false;
}

namespace {

// A lower bound on the largest distance between two of the n points
// point(0..n-1): two farthest-point sweeps (at least half of it; nearly all
// of it on the compact shapes of objects).
template <typename PointAt>
double ExtentLowerBound(int n, const PointAt& point) {
  if (n < 2) return 0.0;
  auto farthest = [&](const Eigen::Vector3f& from) {
    int best = 0;
    float best_d2 = -1.0f;
    for (int i = 0; i < n; ++i) {
      const float d2 = (point(i) - from).squaredNorm();
      if (d2 > best_d2) best_d2 = d2, best = i;
    }
    return best;
  };
  const Eigen::Vector3f a = point(farthest(point(0)));
  return (point(farthest(a)) - a).norm();
}

// Runs task(k, scratch) for k in [0, n) on up to `threads` threads (this
// one included), each with a scratch of its own from `scratch`.
template <typename Task>
void ForEachOnThreads(int n, int threads, std::vector<DetectorScratch>& scratch, const Task& task) {
  threads = std::max(1, std::min(threads, n));
  if (static_cast<int>(scratch.size()) < threads) scratch.resize(threads);
  std::atomic<int> next{0};
  const auto work = [&](DetectorScratch& s) {
    for (int k = next++; k < n; k = next++) task(k, s);
  };
  std::vector<std::thread> helpers;
  for (int t = 1; t < threads; ++t) helpers.emplace_back(work, std::ref(scratch[t]));
  work(scratch[0]);
  for (std::thread& h : helpers) h.join();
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

std::vector<int> Detector::ModelsFor(double extent) const {
  std::vector<int> passed, all;
  for (int m = 0; m < static_cast<int>(models_.size()); ++m) {
    all.push_back(m);
    if (options_.size_gate_rel <= 0 ||
        extent <= options_.size_gate_rel * models_[m]->diameter() + options_.size_gate_margin) {
      passed.push_back(m);
    }
  }
  return passed.empty() ? all : passed;
}

DetectionResult Detector::Detect(const PointCloud& cloud, const std::vector<int>* indices,
                                 DetectorWorkspace& ws) const {
  const auto t0 = ThreadCpuMs();
  // The finite input points: the size gate measures them, and scene
  // preparation takes them instead of filtering the input again.
  ws.finite.clear();
  const Eigen::Index n = indices ? static_cast<Eigen::Index>(indices->size()) : cloud.size();
  for (Eigen::Index k = 0; k < n; ++k) {
    const int i = indices ? (*indices)[k] : static_cast<int>(k);
    KG_CHECK_ARG(i >= 0 && i < cloud.size(), "index ", i, " out of range [0, ", cloud.size(), ")");
    if (cloud.valid(i)) ws.finite.push_back(i);
  }
  const double extent =
      ExtentLowerBound(static_cast<int>(ws.finite.size()),
                       [&](int k) -> Eigen::Vector3f { return cloud.points.col(ws.finite[k]); });
  const std::vector<int> models = ModelsFor(extent);
  ScenePrepOptions prep_options = options_.scene;
  if (options_.scene_sampling_rel > 0) {
    double smallest = models_[models.front()]->diameter();
    for (int m : models) smallest = std::min(smallest, models_[m]->diameter());
    prep_options.sampling_step = options_.scene_sampling_rel * smallest;
  }
  const ScenePrepSummary prep =
      PrepareSceneSurflets(cloud, &ws.finite, prep_options, ws.prep, &ws.scene);
  const auto t1 = ThreadCpuMs();
  DetectionResult result = DetectWith(models, ws.scene, ws);
  result.scene = prep;
  result.scene_extent = extent;
  result.timings.prepare_ms = t1 - t0;
  return result;
}

DetectionResult Detector::Detect(const SceneSurflets& scene, DetectorWorkspace& ws) const {
  const double extent =
      ExtentLowerBound(scene.size(), [&](int i) -> Eigen::Vector3f { return scene.point(i); });
  DetectionResult result = DetectWith(ModelsFor(extent), scene, ws);
  result.scene_extent = extent;
  return result;
}

DetectionResult Detector::DetectWith(const std::vector<int>& models, const SceneSurflets& scene,
                                     DetectorWorkspace& ws) const {
  DetectionResult result;
  result.models_tried = static_cast<int>(models.size());
  result.scene.input_points = result.scene.kept_points = scene.size();
  ws.candidates.clear();
  if (scene.size() < 3) return result;
  const auto t0 = ThreadCpuMs();
  ws.scene_points.resize(3, scene.size());
  ws.scene_normals.resize(3, scene.size());
  for (int i = 0; i < scene.size(); ++i) {
    ws.scene_points.col(i) = scene.point(i);
    ws.scene_normals.col(i) = scene.normal(i);
  }
  ws.scene_tree = KdTree3f(ws.scene_points, ws.scene_normals);
  result.timings.refine_ms += ThreadCpuMs() - t0;
  for (int m : models) DetectModel(m, scene, ws, &result);

  std::stable_sort(ws.candidates.begin(), ws.candidates.end(),
                   [](const Detection& a, const Detection& b) { return a.score > b.score; });
  for (const Detection& c : ws.candidates) {
    if (c.score < options_.min_score) break;
    if (static_cast<int>(result.detections.size()) >= options_.max_detections) break;
    if (options_.suppress_overlaps && OverlapsKept(c, result.detections)) continue;
    result.detections.push_back(c);
  }
  return result;
}

bool Detector::OverlapsKept(const Detection& c, const std::vector<Detection>& kept) const {
  const Eigen::Vector3d centre = c.X_SO * centres_O_[c.model_index].cast<double>();
  for (const Detection& d : kept) {
    const double gate = options_.nms_distance_rel * std::min(models_[c.model_index]->diameter(),
                                                             models_[d.model_index]->diameter());
    if ((centre - d.X_SO * centres_O_[d.model_index].cast<double>()).norm() < gate) return true;
  }
  return false;
}

void Detector::DetectModel(int m, const SceneSurflets& scene, DetectorWorkspace& ws,
                           DetectionResult* result) const {
  const PpfModel& model = *models_[m];
  const double diameter = model.diameter();
  const auto t0 = ThreadCpuMs();
  ws.hypotheses.clear();
  const PpfVoteStats vs = VotePoses(model, scene, options_.vote, ws.vote, &ws.hypotheses);
  result->vote.scene_points = vs.scene_points;
  result->vote.reference_points += vs.reference_points;
  result->vote.pairs += vs.pairs;
  result->vote.hits += vs.hits;
  result->vote.matches += vs.matches;
  result->vote.neighbour_lookups += vs.neighbour_lookups;
  const auto t1 = ThreadCpuMs();
  PoseClusteringOptions copt;
  copt.max_translation = options_.cluster_translation_rel * diameter;
  copt.max_rotation = options_.cluster_rotation;
  copt.max_clusters = options_.clusters_scored;
  ClusterPoses(ws.hypotheses, model.symmetry(), copt, &ws.clusters);
  const auto t2 = ThreadCpuMs();

  // Score every cluster at its vote pose; refine the best few and score
  // again (the clusters, then the refinements, shared by the vote's threads).
  const int threads = options_.vote.threads;
  ws.scored.assign(ws.clusters.size(), Detection{});
  ForEachOnThreads(static_cast<int>(ws.clusters.size()), threads, ws.scratch,
                   [&](int k, DetectorScratch& s) {
                     Detection& d = ws.scored[k];
                     d.object = model.name();
                     d.model_index = m;
                     d.X_SO = ws.clusters[k].X_SO;
                     d.votes = ws.clusters[k].votes;
                     Score(model, m, scene, ws.scene_tree, s, &d);
                   });
  std::stable_sort(ws.scored.begin(), ws.scored.end(),
                   [](const Detection& a, const Detection& b) { return a.score > b.score; });
  const std::size_t kept = options_.refine
                               ? std::min<std::size_t>(ws.scored.size(), options_.clusters_refined)
                               : ws.scored.size();
  if (options_.refine) {
    ForEachOnThreads(static_cast<int>(kept), threads, ws.scratch, [&](int k, DetectorScratch& s) {
      Refine(model, m, scene, ws.scene_tree, s, &ws.scored[k]);
    });
  }
  ws.candidates.insert(ws.candidates.end(), ws.scored.begin(), ws.scored.begin() + kept);
  const auto t3 = ThreadCpuMs();
  result->timings.vote_ms += t1 - t0;
  result->timings.cluster_ms += t2 - t1;
  result->timings.refine_ms += t3 - t2;
}

void Detector::Refine(const PpfModel& model, int m, const SceneSurflets& scene,
                      const KdTree3f& tree, DetectorScratch& s, Detection* d) const {
  const double diameter = model.diameter();
  IcpOptions icp;
  icp.max_iterations = options_.icp_iterations;
  icp.initial_distance = options_.icp_initial_rel * diameter;
  icp.final_distance = options_.icp_final_rel * diameter;
  const float search = radii_[m] + static_cast<float>(options_.inlier_distance_rel * diameter);
  const Eigen::Vector3f centre = (d->X_SO * centres_O_[m].cast<double>()).cast<float>();
  s.local.clear();
  tree.Radius(centre, search, &s.local);
  const int count = static_cast<int>(s.local.size());
  const int stride = std::max(1, (count + options_.icp_max_points - 1) / options_.icp_max_points);
  const int used = (count + stride - 1) / stride;
  s.icp_points.resize(3, used);
  s.icp_normals.resize(3, used);
  for (int j = 0; j < used; ++j) {
    const int i = s.local[j * stride];
    s.icp_points.col(j) = scene.point(i);
    s.icp_normals.col(j) = scene.normal(i);
  }
  const IcpResult r = RefinePose(model, s.icp_points, s.icp_normals, d->X_SO, icp);
  if (!r.failed) {
    d->X_SO = model.symmetry() == Symmetry::kContinuousZ ? CollapseYaw(r.X_SO) : r.X_SO;
    d->refined = true;
    Score(model, m, scene, tree, s, d);
  }
}

Detection Detector::Evaluate(int m, const Pose& X_SO, const SceneSurflets& scene,
                             DetectorWorkspace& ws) const {
  KG_CHECK_ARG(m >= 0 && m < static_cast<int>(models_.size()), "model index ", m,
               " out of range [0, ", models_.size(), ")");
  const PpfModel& model = *models_[m];
  Detection d;
  d.object = model.name();
  d.model_index = m;
  d.X_SO = X_SO;
  if (ws.scratch.empty()) ws.scratch.resize(1);
  Score(model, m, scene, ws.scene_tree, ws.scratch[0], &d);
  if (options_.refine) Refine(model, m, scene, ws.scene_tree, ws.scratch[0], &d);
  return d;
}

void Detector::Score(const PpfModel& model, int m, const SceneSurflets& scene, const KdTree3f& tree,
                     DetectorScratch& s, Detection* d) const {
  const float eps = static_cast<float>(options_.inlier_distance_rel * model.diameter());
  const float eps2 = eps * eps;
  const float min_cos = 0.5f;
  const Eigen::Matrix3f R_SO = d->X_SO.linear().cast<float>();
  const Eigen::Vector3f t_SO = d->X_SO.translation().cast<float>();
  const Eigen::Matrix3f R_OS = R_SO.transpose();
  const Eigen::Vector3f t_OS = -(R_OS * t_SO);

  // Fitness: nearby scene surflets lying on the model surface.
  const Eigen::Vector3f centre = R_SO * centres_O_[m] + t_SO;
  s.local.clear();
  tree.Radius(centre, radii_[m] + eps, &s.local);
  const std::size_t stride = std::max<std::size_t>(1, s.local.size() / options_.score_points);
  int explained = 0, tested = 0;
  for (std::size_t k = 0; k < s.local.size(); k += stride, ++tested) {
    const int i = s.local[k];
    const Eigen::Vector3f p_O = R_OS * scene.point(i) + t_OS;
    float d2 = 0;
    if (model.refine_tree().NearestCompatible(p_O, R_OS * scene.normal(i), min_cos, eps2, &d2) >= 0)
      ++explained;
  }
  d->fitness = tested > 0 ? static_cast<double>(explained) / tested : 0.0;

  // Coverage: model surflets the viewpoint would see (facing it and not
  // hidden behind the model itself, by a coarse z-buffer of the surflets)
  // that a scene surflet confirms. About 2 x score_points surflets are
  // tested, about half of which face the viewpoint.
  const Eigen::Vector3f& view = options_.scene.viewpoint;
  const Eigen::Vector3f to_centre = centre - view;
  const float distance = to_centre.norm();
  if (!(distance > radii_[m])) {
    d->coverage = 0;
    d->score = 0;
    return;
  }
  const Eigen::Vector3f axis = to_centre / distance;
  const Eigen::Vector3f e1 = axis.unitOrthogonal(), e2 = axis.cross(e1);
  const float step = static_cast<float>(model.stats().sampling_step);
  const float cell = 1.5f * step / distance;  // tangent units
  const int half = static_cast<int>(std::ceil(radii_[m] / (distance - radii_[m]) / cell)) + 2;
  const int side = 2 * half + 1;
  s.zbuffer.assign(static_cast<std::size_t>(side) * side, std::numeric_limits<float>::infinity());
  const auto pixel = [&](const Eigen::Vector3f& p_S, float* depth) {
    const Eigen::Vector3f a = p_S - view;
    *depth = a.dot(axis);
    if (*depth <= 0) return -1;
    const int u = half + static_cast<int>(std::floor(a.dot(e1) / *depth / cell + 0.5f));
    const int v = half + static_cast<int>(std::floor(a.dot(e2) / *depth / cell + 0.5f));
    return u >= 1 && v >= 1 && u < side - 1 && v < side - 1 ? v * side + u : -1;
  };
  for (Eigen::Index j = 0; j < model.num_surflets(); ++j) {
    float depth = 0;
    const int px = pixel(R_SO * model.points().col(j) + t_SO, &depth);
    if (px >= 0) s.zbuffer[px] = std::min(s.zbuffer[px], depth);
  }
  const float tolerance = std::max(eps, 2.0f * step);
  const Eigen::Index model_stride =
      std::max<Eigen::Index>(1, model.num_surflets() / (2 * options_.score_points));
  int visible = 0, confirmed = 0;
  for (Eigen::Index j = 0; j < model.num_surflets(); j += model_stride) {
    const Eigen::Vector3f p_S = R_SO * model.points().col(j) + t_SO;
    const Eigen::Vector3f n_S = R_SO * model.normals().col(j);
    if (n_S.dot(view - p_S) <= 0) continue;
    float depth = 0;
    const int px = pixel(p_S, &depth);
    if (px < 0) continue;
    float front = std::numeric_limits<float>::infinity();
    for (int dv = -1; dv <= 1; ++dv) {
      for (int du = -1; du <= 1; ++du) front = std::min(front, s.zbuffer[px + dv * side + du]);
    }
    if (depth > front + tolerance) continue;
    ++visible;
    float d2 = 0;
    if (tree.NearestCompatible(p_S, n_S, min_cos, eps2, &d2) >= 0) ++confirmed;
  }
  d->coverage = visible > 0 ? static_cast<double>(confirmed) / visible : 0.0;
  d->score = d->fitness * d->coverage;
}

}  // namespace kg
