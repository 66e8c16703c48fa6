#include "bench/ppf/ppf_benchmark.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <sstream>

#include "bench/ppf/bench_objects.h"
#include "bench/ppf/bench_scene.h"
#include "bench/ppf/opencv_ppf_baseline.h"
#include "bench/ppf/pcl_ppf_baseline.h"
#include "bench/ppf/pose_error.h"
#include "bench/stats/sample_stats.h"
#include "runtime/common/atomic_file.h"
#include "runtime/common/cpu_clock.h"
#include "runtime/common/error.h"
#include "runtime/hardware/camera.h"
#include "runtime/perception/cluster_interpretation.h"
#include "viz/figure.h"

namespace kg {

bool PpfBenchOptions::IsValid(std::string* error) const {
  std::ostringstream why;
  std::string sub;
  if (noise_levels.empty())
    why << "noise_levels must not be empty";
  else if (std::find(noise_levels.begin(), noise_levels.end(), reference_noise) ==
           noise_levels.end())
    why << "reference_noise " << reference_noise << " is not one of the noise levels";
  else if (scenes_per_level < 1)
    why << "scenes_per_level must be >= 1, got " << scenes_per_level;
  else if (!(max_occlusion >= 0) || max_occlusion >= 1)
    why << "max_occlusion must be in [0, 1), got " << max_occlusion;
  else if (baseline_scenes < 0 || baseline_scenes > scenes_per_level)
    why << "baseline_scenes must be in [0, scenes_per_level], got " << baseline_scenes;
  else if (sweep_scenes < 0 || sweep_scenes > scenes_per_level)
    why << "sweep_scenes must be in [0, scenes_per_level], got " << sweep_scenes;
  else if (sweep_resolution_scale < 1 || sweep_resolution_scale > 4)
    why << "sweep_resolution_scale must be in [1, 4], got " << sweep_resolution_scale;
  else if (open_set_scenes < 0)
    why << "open_set_scenes must be >= 0, got " << open_set_scenes;
  else if (!build.IsValid(&sub))
    why << "build: " << sub;
  else if (!detector.IsValid(&sub))
    why << "detector: " << sub;
  for (int b : size_sweep) {
    if (why.tellp() == 0 && b < 10) why << "size_sweep budgets must be >= 10, got " << b;
  }
  for (double l : noise_levels) {
    if (why.tellp() == 0 && (!(l >= 0) || l > 10))
      why << "noise levels must be in [0, 10], got " << l;
  }
  if (why.tellp() == 0) return true;
  if (error) *error = why.str();
  return false;
}

namespace {

const char* kSymmetric = "symmetric";
const char* kDrost = "drost";
const char* kSymmetric2 = "symmetric_2threads";  // sweep only: wall clock, votes on two threads
// The symmetric model through the perception path of `kgrasp detect` and the
// pipeline (runtime/perception/cluster_interpretation.h): the detector on the
// cluster of the cloud, then the upright prior, turned-over check and
// snapping onto the segmented table; the pose of the best candidate, named or
// "unknown" (the open-set rates measure that decision).
const char* kSymmetricUpright = "symmetric_upright";
const char* kOpenCv = "opencv";
const char* kPcl = "pcl";

// Everything one object needs: models, detectors, baselines.
struct ObjectSetup {
  BenchObject object;
  std::shared_ptr<const PpfModel> pruned, full;  // pruned == full for objects without symmetry
  std::unique_ptr<Detector> det_pruned, det_full;
  std::unique_ptr<Detector> det_pruned_2;  // the pruned model, votes on two threads
  std::unique_ptr<Detector> det_upright;   // the pruned model, no suppression (kSymmetricUpright)
  std::unique_ptr<PoseEstimator> opencv, pcl;
};

PpfBenchRecord Evaluate(const ObjectSetup& o, const std::string& method,
                        const std::vector<Pose>& poses, const Pose& X_CO) {
  PpfBenchRecord r;
  r.object = o.object.name;
  r.method = method;
  r.symmetric = o.object.symmetry == Symmetry::kContinuousZ;
  r.found = !poses.empty();
  if (r.found) {
    const PoseError e = EvaluatePose(poses[0], X_CO, o.object.symmetry, o.full->diameter(),
                                     o.full->refine_points());
    r.recognised = e.recognised;
    r.axis_deg = e.axis_deg;
    r.translation_mm = 1000.0 * e.translation;
    r.add_mm = 1000.0 * e.add;
  }
  return r;
}

// Our detector on prepared surflets, timed in process CPU time.
PpfBenchRecord RunOurs(const ObjectSetup& o, const Detector& det, const std::string& method,
                       const SceneSurflets& scene, const Pose& X_CO, DetectorWorkspace& ws,
                       DetectionResult* out = nullptr) {
  const double t0 = ProcessCpuMs();
  DetectionResult r = det.Detect(scene, ws);
  const double t1 = ProcessCpuMs();
  std::vector<Pose> poses;
  if (!r.detections.empty()) poses.push_back(r.detections[0].X_SO);
  PpfBenchRecord rec = Evaluate(o, method, poses, X_CO);
  rec.total_ms = t1 - t0;
  rec.vote_ms = r.timings.vote_ms;
  rec.cluster_ms = r.timings.cluster_ms;
  rec.refine_ms = r.timings.refine_ms;
  rec.scene_points = scene.size();
  if (out) *out = std::move(r);
  return rec;
}

// kSymmetricUpright on the scene's cluster, timed in process CPU time.
PpfBenchRecord RunPerception(const ObjectSetup& o, const BenchScene& bs, DetectorWorkspace& ws) {
  const double t0 = ProcessCpuMs();
  const DetectionResult r = o.det_upright->Detect(bs.cloud_C, &bs.cluster, ws);
  std::optional<Eigen::Hyperplane<float, 3>> table;
  if (bs.status != TableTopStatus::kNoPlane)
    table = Eigen::Hyperplane<float, 3>(bs.table_normal, bs.table_offset);
  const ClusterInterpretation ci = InterpretCluster(*o.det_upright, r, bs.cloud_C, bs.cluster,
                                                    Eigen::Vector3f::Zero(), table, {}, ws);
  const double t1 = ProcessCpuMs();
  std::vector<Pose> poses;
  if (ci.has_candidate) poses.push_back(ci.X_SO);
  PpfBenchRecord rec = Evaluate(o, kSymmetricUpright, poses, bs.X_CO);
  rec.total_ms = t1 - t0;
  rec.vote_ms = r.timings.vote_ms;
  rec.cluster_ms = r.timings.cluster_ms;
  rec.refine_ms = t1 - t0 - r.timings.vote_ms - r.timings.cluster_ms;  // with prep and verification
  rec.scene_points = r.scene.kept_points;
  return rec;
}

PpfBenchRecord RunBaseline(const ObjectSetup& o, PoseEstimator& est, const std::string& method,
                           const SceneSurflets& scene, const Pose& X_CO) {
  const double t0 = ProcessCpuMs();
  const PoseEstimate e = est.Estimate(scene);
  const double t1 = ProcessCpuMs();
  PpfBenchRecord rec = Evaluate(o, method, e.X_SO, X_CO);
  rec.total_ms = t1 - t0;
  rec.vote_ms = e.vote_ms;
  rec.cluster_ms = e.cluster_ms;
  rec.refine_ms = e.refine_ms;
  rec.scene_points = scene.size();
  return rec;
}

unsigned SceneSeed(std::uint32_t seed, int object, int level, int scene) {
  return seed * 1000003u + static_cast<unsigned>(object) * 10007u +
         static_cast<unsigned>(level) * 101u + static_cast<unsigned>(scene);
}

// Pixel coordinates of a camera-frame point.
bool Project(const Eigen::Vector3d& p_C, double* u, double* v) {
  if (p_C.z() <= 0) return false;
  const CameraIntrinsics k;
  const Eigen::Vector2d uv = k.Project(p_C);
  *u = uv.x();
  *v = uv.y();
  return true;
}

}  // namespace

PpfBenchResult RunPpfBenchmark(const PpfBenchOptions& options, const PpfBenchProgress& progress) {
  std::string why;
  KG_CHECK_ARG(options.IsValid(&why), "options: ", why);
  const auto start = std::chrono::steady_clock::now();
  PpfBenchResult result;
  result.options = options;
  std::vector<BenchObject> all = BenchObjects();
  std::vector<BenchObject> objects;
  if (options.objects.empty()) {
    objects = all;
  } else {
    for (const std::string& name : options.objects) {
      const auto it = std::find_if(all.begin(), all.end(),
                                   [&](const BenchObject& b) { return b.name == name; });
      if (it == all.end()) {
        std::string names;
        for (const BenchObject& b : all) names += (names.empty() ? "" : ", ") + b.name;
        throw ArgumentError("RunPpfBenchmark: unknown object '" + name + "' (expected one of " +
                            names + ")");
      }
      objects.push_back(*it);
    }
  }
  std::size_t current = 0;  // object being run
  const auto say = [&](const std::string& s) {
    if (!progress) return;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    char head[64];
    std::snprintf(head, sizeof(head), "[%.0f s, object %zu/%zu] ", elapsed, current + 1,
                  objects.size());
    progress(head + s);
  };
  std::int64_t opencv_pairs = 0, pcl_pairs = 0;
  bool example_taken = false;
  std::vector<std::shared_ptr<const PpfModel>> all_pruned, all_full;  // for the open set

  for (std::size_t oi = 0; oi < objects.size(); ++oi) {
    current = oi;
    ObjectSetup o;
    o.object = objects[oi];
    const bool symmetric = o.object.symmetry == Symmetry::kContinuousZ;
    say(o.object.name + ": building models");
    PpfBuildOptions build = options.build;
    build.seed = options.seed;
    build.mode.reset();
    PpfBuildResult pruned = BuildPpfModel(o.object.mesh, o.object.symmetry, o.object.name, build);
    result.models.push_back(
        {o.object.name, std::string(ToString(pruned.summary.mode)), pruned.summary});
    o.pruned = std::make_shared<const PpfModel>(std::move(pruned.model));
    if (symmetric) {
      build.mode = PpfMode::kDrost;
      PpfBuildResult full = BuildPpfModel(o.object.mesh, o.object.symmetry, o.object.name, build);
      result.models.push_back(
          {o.object.name, std::string(ToString(full.summary.mode)), full.summary});
      o.full = std::make_shared<const PpfModel>(std::move(full.model));
    } else {
      o.full = o.pruned;
    }
    all_pruned.push_back(o.pruned);
    all_full.push_back(o.full);
    o.det_pruned = std::make_unique<Detector>(
        std::vector<std::shared_ptr<const PpfModel>>{o.pruned}, options.detector);
    o.det_full = std::make_unique<Detector>(std::vector<std::shared_ptr<const PpfModel>>{o.full},
                                            options.detector);
    DetectorOptions two = options.detector;
    two.vote.threads = 2;
    o.det_pruned_2 =
        std::make_unique<Detector>(std::vector<std::shared_ptr<const PpfModel>>{o.pruned}, two);
    DetectorOptions perception = options.detector;
    perception.suppress_overlaps = false;  // one cluster is one object
    o.det_upright = std::make_unique<Detector>(
        std::vector<std::shared_ptr<const PpfModel>>{o.pruned}, perception);
    if (options.baseline_scenes > 0 && options.run_opencv) {
      say(o.object.name + ": training OpenCV surface_matching");
      auto cv = std::make_unique<OpenCvPpfBaseline>(*o.full);
      opencv_pairs += cv->stored_pairs();
      o.opencv = std::move(cv);
    }
    if (options.baseline_scenes > 0 && options.run_pcl) {
      say(o.object.name + ": training PCL PPF");
      auto pcl = std::make_unique<PclPpfBaseline>(*o.full);
      pcl_pairs += pcl->stored_pairs();
      o.pcl = std::move(pcl);
    }
    DetectorWorkspace ws;
    ScenePrepWorkspace prep_ws;
    SceneSurflets scene;
    const ScenePrepOptions prep = o.det_pruned->options().scene;

    for (std::size_t li = 0; li < options.noise_levels.size(); ++li) {
      const double level = options.noise_levels[li];
      const bool reference = level == options.reference_noise;
      for (int k = 0; k < options.scenes_per_level; ++k) {
        char msg[160];
        std::snprintf(msg, sizeof(msg), "%s noise %.1f: scene %d/%d", o.object.name.c_str(), level,
                      k + 1, options.scenes_per_level);
        say(msg);
        BenchSceneOptions so;
        so.noise_level = level;
        so.max_occlusion = options.max_occlusion;
        so.seed = SceneSeed(options.seed, static_cast<int>(oi), static_cast<int>(li), k);
        const BenchScene bs = MakeBenchScene(o.object, so);
        const bool subset = reference && k < options.baseline_scenes;
        std::vector<PpfBenchRecord> recs;
        std::vector<std::string> methods = {kSymmetric, kDrost, kSymmetricUpright};
        if (subset && o.opencv) methods.push_back(kOpenCv);
        if (subset && o.pcl) methods.push_back(kPcl);
        if (bs.cluster.empty()) {
          for (const std::string& m : methods) recs.push_back(Evaluate(o, m, {}, bs.X_CO));
        } else {
          PrepareSceneSurflets(bs.cloud_C, &bs.cluster, prep, prep_ws, &scene);
          DetectionResult example;
          recs.push_back(RunOurs(o, *o.det_pruned, kSymmetric, scene, bs.X_CO, ws, &example));
          recs.push_back(RunOurs(o, *o.det_full, kDrost, scene, bs.X_CO, ws));
          recs.push_back(RunPerception(o, bs, ws));
          if (subset && o.opencv) {
            say(std::string(msg) + " (OpenCV)");
            recs.push_back(RunBaseline(o, *o.opencv, kOpenCv, scene, bs.X_CO));
          }
          if (subset && o.pcl) {
            say(std::string(msg) + " (PCL)");
            recs.push_back(RunBaseline(o, *o.pcl, kPcl, scene, bs.X_CO));
          }
          if (reference && !example_taken && !example.detections.empty()) {
            example_taken = true;
            const CameraIntrinsics intr;
            result.example_depth.resize(intr.height, intr.width);
            for (int v = 0; v < intr.height; ++v) {
              for (int u = 0; u < intr.width; ++u)
                result.example_depth(v, u) = bs.cloud_C.points(2, v * intr.width + u);
            }
            const Pose X_CO = example.detections[0].X_SO;
            for (Eigen::Index j = 0; j < o.pruned->num_surflets(); ++j) {
              double u = 0, v = 0;
              if (Project(X_CO * o.pruned->points().col(j).cast<double>(), &u, &v)) {
                result.example_u.push_back(u);
                result.example_v.push_back(v);
              }
            }
            char cap[200];
            std::snprintf(cap, sizeof(cap),
                          "%s, noise %.1f, %.0f%% cut: symmetric-mode detection (score %.2f)",
                          o.object.name.c_str(), level, 100.0 * bs.occlusion,
                          example.detections[0].score);
            result.example_caption = cap;
          }
        }
        for (PpfBenchRecord& r : recs) {
          r.noise = level;
          r.occlusion = bs.occlusion;
          r.scene = k;
          r.baseline_subset = subset;
          r.segmented = !bs.cluster.empty();
          result.records.push_back(r);
        }
        // The |S| sweep on the first scenes of the reference level.
        if (reference && symmetric && k < options.sweep_scenes && !options.size_sweep.empty()) {
          BenchSceneOptions sweep_so = so;
          sweep_so.resolution_scale = options.sweep_resolution_scale;
          const BenchScene big = MakeBenchScene(o.object, sweep_so);
          const int largest =
              *std::max_element(options.size_sweep.begin(), options.size_sweep.end());
          for (int budget : options.size_sweep) {
            if (big.cluster.empty()) break;
            say(std::string(msg) + ": |S| sweep, budget " + std::to_string(budget));
            ScenePrepOptions sweep_prep = prep;
            sweep_prep.sampling_step = 0;
            sweep_prep.max_points = budget;
            sweep_prep.organised_window *= options.sweep_resolution_scale;
            PrepareSceneSurflets(big.cloud_C, &big.cluster, sweep_prep, prep_ws, &scene);
            const auto add = [&](const PpfBenchRecord& r, const PpfVoteStats& vs) {
              result.sweep.push_back(PpfSweepRecord{
                  o.object.name, r.method, k, budget, scene.size(), vs.reference_points, vs.pairs,
                  vs.matches, r.total_ms, r.vote_ms, r.cluster_ms, r.refine_ms, r.recognised});
            };
            for (const auto& [method, det] :
                 {std::pair<const char*, const Detector*>{kSymmetric, o.det_pruned.get()},
                  {kDrost, o.det_full.get()}}) {
              DetectionResult dr;
              add(RunOurs(o, *det, method, scene, big.X_CO, ws, &dr), dr.vote);
            }
            {  // two threads: wall clock (the CPU time of both threads is the one-thread figure)
              const auto w0 = std::chrono::steady_clock::now();
              DetectionResult dr = o.det_pruned_2->Detect(scene, ws);
              const double wall =
                  std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - w0)
                      .count();
              std::vector<Pose> poses;
              if (!dr.detections.empty()) poses.push_back(dr.detections[0].X_SO);
              PpfBenchRecord rec = Evaluate(o, kSymmetric2, poses, big.X_CO);
              rec.total_ms = wall;
              rec.vote_ms = dr.timings.vote_ms;  // this thread's CPU time per stage
              rec.cluster_ms = dr.timings.cluster_ms;
              rec.refine_ms = dr.timings.refine_ms;
              add(rec, dr.vote);
            }
            if (budget == largest && k < options.baseline_scenes) {
              if (o.opencv) add(RunBaseline(o, *o.opencv, kOpenCv, scene, big.X_CO), {});
              if (o.pcl) add(RunBaseline(o, *o.pcl, kPcl, scene, big.X_CO), {});
            }
          }
        }
      }
    }
  }
  if (options.open_set_scenes > 0) {
    OpenSetOptions os;
    os.scenes_per_object = options.open_set_scenes;
    os.noise_level = options.reference_noise;
    os.max_occlusion = options.max_occlusion;
    os.seed = options.seed;
    os.detector = options.detector;
    for (const auto& [method, models] :
         {std::pair<const char*, const std::vector<std::shared_ptr<const PpfModel>>*>{kSymmetric,
                                                                                      &all_pruned},
          {kDrost, &all_full}}) {
      result.open_set.emplace_back(
          method, RunOpenSet(*models, objects, os, [&, name = method](const std::string& s) {
            say(std::string(name) + " " + s);
          }));
    }
  }
  if (opencv_pairs > 0) result.baseline_pairs.emplace_back(kOpenCv, opencv_pairs);
  if (pcl_pairs > 0) result.baseline_pairs.emplace_back(kPcl, pcl_pairs);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

namespace {

struct Group {
  int n = 0, recognised = 0;
  std::vector<double> total, vote, cluster, refine, points;
  void Add(const PpfBenchRecord& r) {
    ++n;
    recognised += r.recognised ? 1 : 0;
    if (r.found || r.total_ms > 0) {
      total.push_back(r.total_ms);
      vote.push_back(r.vote_ms);
      cluster.push_back(r.cluster_ms);
      refine.push_back(r.refine_ms);
      points.push_back(r.scene_points);
    }
  }
  double rate() const { return n > 0 ? static_cast<double>(recognised) / n : 0.0; }
};

std::vector<std::string> Methods(const PpfBenchResult& r) {
  std::vector<std::string> out;
  for (const char* m : {kSymmetric, kDrost, kSymmetricUpright, kOpenCv, kPcl}) {
    if (std::any_of(r.records.begin(), r.records.end(),
                    [&](const PpfBenchRecord& x) { return x.method == m; })) {
      out.push_back(m);
    }
  }
  return out;
}

// pairs stored (summed over objects) and the mean discarded fraction over
// the symmetric objects, of the models a method uses.
std::pair<std::int64_t, double> ModelPairs(const PpfBenchResult& r, const std::string& method) {
  for (const auto& [m, pairs] : r.baseline_pairs) {
    if (m == method) return {pairs, 0.0};
  }
  std::map<std::string, const PpfBuildSummary*> chosen;
  for (const PpfBenchModel& m : r.models) {
    const bool pruned = m.summary.mode == PpfMode::kSymmetric;
    if ((method == kSymmetric || method == kSymmetricUpright) &&
        (pruned || !chosen.count(m.object)))
      chosen[m.object] = &m.summary;
    if (method == kDrost && m.summary.mode == PpfMode::kDrost) chosen[m.object] = &m.summary;
  }
  std::int64_t stored = 0;
  double discarded = 0;
  int symmetric = 0;
  for (const auto& [object, s] : chosen) {
    stored += s->pairs_stored;
    if (s->mode == PpfMode::kSymmetric) {
      discarded += s->discarded_fraction;
      ++symmetric;
    }
  }
  return {stored, symmetric > 0 ? discarded / symmetric : 0.0};
}

nlohmann::json GroupJson(const Group& g) {
  return {{"scenes", g.n},
          {"recognition_rate", g.rate()},
          {"median_ms", Median(g.total)},
          {"median_vote_ms", Median(g.vote)},
          {"median_cluster_ms", Median(g.cluster)},
          {"median_refine_ms", Median(g.refine)},
          {"median_scene_points", Median(g.points)}};
}

}  // namespace

nlohmann::json PpfBenchJson(const PpfBenchResult& r) {
  const PpfBenchOptions& o = r.options;
  nlohmann::json j;
  j["options"] = {{"objects", o.objects},
                  {"noise_levels", o.noise_levels},
                  {"reference_noise", o.reference_noise},
                  {"scenes_per_level", o.scenes_per_level},
                  {"max_occlusion", o.max_occlusion},
                  {"baseline_scenes", o.baseline_scenes},
                  {"size_sweep", o.size_sweep},
                  {"sweep_scenes", o.sweep_scenes},
                  {"sweep_resolution_scale", o.sweep_resolution_scale},
                  {"seed", o.seed},
                  {"reference_fraction", o.detector.vote.reference_fraction},
                  {"max_references", o.detector.vote.max_references},
                  {"scene_sampling_rel", o.detector.scene_sampling_rel},
                  {"sampling_step_rel", o.build.sampling_step_rel},
                  {"distance_step_rel", o.build.distance_step_rel},
                  {"num_angle_bins", o.build.num_angle_bins},
                  {"num_alpha_bins", o.build.num_alpha_bins},
                  {"d_th_rel", o.build.d_th_rel},
                  {"alpha_th_deg", o.build.alpha_th * 180.0 / M_PI},
                  {"timing", "process CPU time per detection, scene surflets given (one thread)"}};
  j["models"] = nlohmann::json::array();
  for (const PpfBenchModel& m : r.models) {
    j["models"].push_back({{"object", m.object},
                           {"mode", m.mode},
                           {"surflets", m.summary.surflets},
                           {"rows", m.summary.rows},
                           {"keys", m.summary.keys},
                           {"pairs_total", m.summary.pairs_total},
                           {"pairs_stored", m.summary.pairs_stored},
                           {"pairs_discarded_fraction", m.summary.discarded_fraction},
                           {"quantisation", m.summary.quantisation},
                           {"build_s", m.summary.seconds}});
  }
  const std::vector<std::string> methods = Methods(r);
  j["summary"] = nlohmann::json::array();
  for (const std::string& m : methods) {
    Group all, sym_ref, asym;
    for (const PpfBenchRecord& x : r.records) {
      if (x.method != m) continue;
      all.Add(x);
      if (x.symmetric && x.noise == o.reference_noise) sym_ref.Add(x);
      if (!x.symmetric) asym.Add(x);
    }
    const auto [stored, discarded] = ModelPairs(r, m);
    nlohmann::json e = GroupJson(all);
    e["method"] = m;
    e["recognition_rate_symmetric_reference_noise"] = sym_ref.rate();
    e["scenes_symmetric_reference_noise"] = sym_ref.n;
    e["recognition_rate_asymmetric"] = asym.rate();
    e["scenes_asymmetric"] = asym.n;
    e["pairs_stored"] = stored;
    e["pairs_discarded_fraction"] = discarded;
    e["unknown_correct_rate"] = nullptr;
    e["wrong_name_rate"] = nullptr;
    for (const auto& [method, os] : r.open_set) {
      if (method != m) continue;
      const OpenSetRates rates = RatesAt(os, os.options.interpretation.min_score);
      e["unknown_correct_rate"] = rates.unknown_correct_rate;
      e["wrong_name_rate"] = rates.wrong_name_rate;
      e["open_set_known_correct_rate"] = rates.known_correct_rate;
      e["open_set_scenes"] = {{"known", rates.known}, {"unknown", rates.unknown}};
    }
    j["summary"].push_back(e);
  }
  j["by_noise"] = nlohmann::json::array();
  for (const std::string& m :
       {std::string(kSymmetric), std::string(kDrost), std::string(kSymmetricUpright)}) {
    for (double level : o.noise_levels) {
      for (bool symmetric : {true, false}) {
        Group g;
        for (const PpfBenchRecord& x : r.records) {
          if (x.method == m && x.noise == level && x.symmetric == symmetric) g.Add(x);
        }
        if (g.n == 0) continue;
        nlohmann::json e = GroupJson(g);
        e["method"] = m;
        e["noise"] = level;
        e["objects"] = symmetric ? "symmetric" : "asymmetric";
        j["by_noise"].push_back(e);
      }
    }
  }
  j["by_object"] = nlohmann::json::array();
  std::vector<std::string> names;
  for (const PpfBenchRecord& x : r.records) {
    if (std::find(names.begin(), names.end(), x.object) == names.end()) names.push_back(x.object);
  }
  for (const std::string& name : names) {
    for (const std::string& m : methods) {
      Group g, ref;
      for (const PpfBenchRecord& x : r.records) {
        if (x.method != m || x.object != name) continue;
        g.Add(x);
        if (x.noise == o.reference_noise) ref.Add(x);
      }
      if (g.n == 0) continue;
      nlohmann::json e = GroupJson(g);
      e["object"] = name;
      e["method"] = m;
      e["recognition_rate_reference_noise"] = ref.rate();
      j["by_object"].push_back(e);
    }
  }
  // The baseline subset: every method on exactly the same scenes.
  j["baseline_subset"] = nlohmann::json::array();
  std::map<std::string, Group> subset;
  for (const PpfBenchRecord& x : r.records) {
    if (x.baseline_subset) subset[x.method].Add(x);
  }
  for (const std::string& m : methods) {
    if (!subset.count(m)) continue;
    nlohmann::json e = GroupJson(subset[m]);
    e["method"] = m;
    j["baseline_subset"].push_back(e);
  }
  // Ratios of median times; symmetric vs drost per scene at the reference noise (symmetric
  // objects).
  nlohmann::json ratios = nlohmann::json::object();
  std::vector<double> per_scene;
  std::map<std::string, double> sym_time;
  for (const PpfBenchRecord& x : r.records) {
    if (x.symmetric && x.noise == o.reference_noise && x.method == kSymmetric && x.found) {
      sym_time[x.object + "/" + std::to_string(x.scene)] = x.total_ms;
    }
  }
  for (const PpfBenchRecord& x : r.records) {
    const auto it = sym_time.find(x.object + "/" + std::to_string(x.scene));
    if (x.symmetric && x.noise == o.reference_noise && x.method == kDrost && x.found &&
        it != sym_time.end() && it->second > 0) {
      per_scene.push_back(x.total_ms / it->second);
    }
  }
  ratios["drost_over_symmetric_median_per_scene"] = Median(per_scene);
  if (subset.count(kSymmetric)) {
    const double ours = Median(subset[kSymmetric].total);
    for (const char* m : {kOpenCv, kPcl, kDrost}) {
      if (subset.count(m) && ours > 0)
        ratios[std::string(m) + "_over_symmetric_baseline_subset"] = Median(subset[m].total) / ours;
    }
  }
  j["ratios"] = ratios;
  j["sweep"] = nlohmann::json::array();
  for (int budget : o.size_sweep) {
    for (const char* m : {kSymmetric, kSymmetric2, kDrost, kOpenCv, kPcl}) {
      Group g;
      std::vector<double> refs, pairs, votes;
      for (const PpfSweepRecord& s : r.sweep) {
        if (s.budget != budget || s.method != m) continue;
        PpfBenchRecord x;
        x.recognised = s.recognised;
        x.found = true;
        x.total_ms = s.total_ms, x.vote_ms = s.vote_ms, x.cluster_ms = s.cluster_ms,
        x.refine_ms = s.refine_ms;
        x.scene_points = s.scene_points;
        g.Add(x);
        refs.push_back(s.reference_points);
        pairs.push_back(static_cast<double>(s.pairs));
        votes.push_back(static_cast<double>(s.votes));
      }
      if (g.n == 0) continue;
      nlohmann::json e = GroupJson(g);
      e["method"] = m;
      e["budget"] = budget;
      e["median_reference_points"] = Median(refs);
      e["median_pairs"] = Median(pairs);
      e["median_votes"] = Median(votes);
      j["sweep"].push_back(e);
    }
  }
  // Per-scene ratios at the largest budget (the paper's |S| ~ 5000): the
  // other method's time over symmetric mode's on the same scene.
  if (!o.size_sweep.empty()) {
    const int largest = *std::max_element(o.size_sweep.begin(), o.size_sweep.end());
    std::map<std::string, const PpfSweepRecord*> sym;
    for (const PpfSweepRecord& s : r.sweep) {
      if (s.budget == largest && s.method == kSymmetric)
        sym[s.object + "/" + std::to_string(s.scene)] = &s;
    }
    nlohmann::json sweep_ratios = nlohmann::json::object();
    for (const char* m : {kDrost, kOpenCv, kPcl}) {
      std::vector<double> total, vote, votes;
      for (const PpfSweepRecord& s : r.sweep) {
        const auto it = sym.find(s.object + "/" + std::to_string(s.scene));
        if (s.budget != largest || s.method != m || it == sym.end() || it->second->total_ms <= 0)
          continue;
        total.push_back(s.total_ms / it->second->total_ms);
        if (it->second->vote_ms > 0) vote.push_back(s.vote_ms / it->second->vote_ms);
        if (it->second->votes > 0 && s.votes > 0)
          votes.push_back(static_cast<double>(s.votes) / it->second->votes);
      }
      if (total.empty()) continue;
      sweep_ratios[std::string(m) + "_over_symmetric_total"] = Median(total);
      if (std::string(m) == kDrost) {
        sweep_ratios["drost_over_symmetric_vote_stage"] = Median(vote);
        sweep_ratios["drost_over_symmetric_votes_cast"] = Median(votes);
      }
    }
    sweep_ratios["budget"] = largest;
    j["sweep_ratios"] = sweep_ratios;
  }
  j["records"] = nlohmann::json::array();
  for (const PpfBenchRecord& x : r.records) {
    j["records"].push_back({{"object", x.object},
                            {"method", x.method},
                            {"noise", x.noise},
                            {"scene", x.scene},
                            {"occlusion", x.occlusion},
                            {"segmented", x.segmented},
                            {"found", x.found},
                            {"recognised", x.recognised},
                            {"axis_deg", x.axis_deg},
                            {"translation_mm", x.translation_mm},
                            {"add_mm", x.add_mm},
                            {"scene_points", x.scene_points},
                            {"total_ms", x.total_ms},
                            {"vote_ms", x.vote_ms},
                            {"cluster_ms", x.cluster_ms},
                            {"refine_ms", x.refine_ms},
                            {"baseline_subset", x.baseline_subset}});
  }
  j["seconds"] = r.seconds;
  return j;
}

std::vector<std::string> PpfBenchReport(const PpfBenchResult& r) {
  const nlohmann::json j = PpfBenchJson(r);
  std::vector<std::string> out;
  char line[400];
  for (const auto& m : j["models"]) {
    std::snprintf(
        line, sizeof(line),
        "model %-12s %-9s %5d surflets %4d rows %9lld of %9lld pairs stored (%5.1f%% discarded)",
        m["object"].get<std::string>().c_str(), m["mode"].get<std::string>().c_str(),
        m["surflets"].get<int>(), m["rows"].get<int>(), m["pairs_stored"].get<long long>(),
        m["pairs_total"].get<long long>(), 100.0 * m["pairs_discarded_fraction"].get<double>());
    out.push_back(line);
  }
  out.push_back(
      "method      scenes  recog  recog(sym,ref)  recog(asym)  median ms (vote/cluster/refine)  "
      "|S|  pairs stored  discarded");
  for (const auto& s : j["summary"]) {
    std::snprintf(
        line, sizeof(line),
        "%-10s %7d  %5.1f%%  %13.1f%%  %10.1f%%  %8.2f (%.2f/%.2f/%.2f)  %6.0f  %12lld  %8.1f%%",
        s["method"].get<std::string>().c_str(), s["scenes"].get<int>(),
        100.0 * s["recognition_rate"].get<double>(),
        100.0 * s["recognition_rate_symmetric_reference_noise"].get<double>(),
        100.0 * s["recognition_rate_asymmetric"].get<double>(), s["median_ms"].get<double>(),
        s["median_vote_ms"].get<double>(), s["median_cluster_ms"].get<double>(),
        s["median_refine_ms"].get<double>(), s["median_scene_points"].get<double>(),
        s["pairs_stored"].get<long long>(), 100.0 * s["pairs_discarded_fraction"].get<double>());
    out.push_back(line);
  }
  for (const auto& [method, os] : r.open_set) {
    const OpenSetRates rates = RatesAt(os, os.options.interpretation.min_score);
    std::snprintf(line, sizeof(line),
                  "open set %-10s %d known / %d unknown scenes: unknown answered unknown %5.1f%%, "
                  "wrong names %4.1f%%, known named right %5.1f%% (min_score %.2f)",
                  method.c_str(), rates.known, rates.unknown, 100.0 * rates.unknown_correct_rate,
                  100.0 * rates.wrong_name_rate, 100.0 * rates.known_correct_rate, rates.threshold);
    out.push_back(line);
  }
  for (const auto& n : j["by_noise"]) {
    std::snprintf(line, sizeof(line),
                  "noise %.1f %-10s %-10s %4d scenes  recognition %5.1f%%  median %.2f ms",
                  n["noise"].get<double>(), n["objects"].get<std::string>().c_str(),
                  n["method"].get<std::string>().c_str(), n["scenes"].get<int>(),
                  100.0 * n["recognition_rate"].get<double>(), n["median_ms"].get<double>());
    out.push_back(line);
  }
  for (const auto& s : j["baseline_subset"]) {
    std::snprintf(line, sizeof(line),
                  "baseline subset %-10s %4d scenes  recognition %5.1f%%  median %.2f ms",
                  s["method"].get<std::string>().c_str(), s["scenes"].get<int>(),
                  100.0 * s["recognition_rate"].get<double>(), s["median_ms"].get<double>());
    out.push_back(line);
  }
  for (const auto& [k, v] : j["ratios"].items()) {
    std::snprintf(line, sizeof(line), "ratio %s = %.1f", k.c_str(), v.get<double>());
    out.push_back(line);
  }
  for (const auto& s : j["sweep"]) {
    std::snprintf(line, sizeof(line),
                  "sweep |S| <= %5d  %-10s %3d scenes |S| %6.0f |Rs| %5.0f  votes %9.0f  "
                  "recognition %5.1f%%  median %.2f ms (vote %.2f, cluster %.2f, refine %.2f)",
                  s["budget"].get<int>(), s["method"].get<std::string>().c_str(),
                  s["scenes"].get<int>(), s["median_scene_points"].get<double>(),
                  s["median_reference_points"].get<double>(), s["median_votes"].get<double>(),
                  100.0 * s["recognition_rate"].get<double>(), s["median_ms"].get<double>(),
                  s["median_vote_ms"].get<double>(), s["median_cluster_ms"].get<double>(),
                  s["median_refine_ms"].get<double>());
    out.push_back(line);
  }
  if (j.contains("sweep_ratios")) {
    for (const auto& [k, v] : j["sweep_ratios"].items()) {
      if (k == "budget") continue;
      std::snprintf(line, sizeof(line), "sweep ratio at |S| <= %d (median per scene): %s = %.1f",
                    j["sweep_ratios"]["budget"].get<int>(), k.c_str(), v.get<double>());
      out.push_back(line);
    }
  }
  return out;
}

void SavePpfBenchFigure(const PpfBenchResult& r, const std::string& png_path) {
  const nlohmann::json j = PpfBenchJson(r);
  viz::Figure fig(1400, 1000, 2, 2);
  fig.SetTitle("kgrasp bench ppf: symmetric-mode PPF vs Drost mode (paper Fig. 6) and baselines");
  viz::Panel& rec = fig.panel(0, 0);
  viz::Panel& time = fig.panel(0, 1);
  rec.SetTitle("recognition rate, symmetric objects (<= 30% cut)");
  rec.SetLabels("noise (x Xtion model)", "recognition rate");
  time.SetTitle("median detection time, symmetric objects");
  time.SetLabels("noise (x Xtion model)", "CPU ms per detection");
  time.SetLogY(true);
  int colour = 0;
  for (const char* m : {kSymmetric, kDrost, kSymmetricUpright}) {
    std::vector<double> x, y, t;
    for (const auto& n : j["by_noise"]) {
      if (n["method"] != m || n["objects"] != "symmetric") continue;
      x.push_back(n["noise"].get<double>());
      y.push_back(n["recognition_rate"].get<double>());
      t.push_back(std::max(1e-3, n["median_ms"].get<double>()));
    }
    rec.Line(x, y, viz::Palette(colour), 2.0, m);
    rec.Scatter(x, y, viz::Palette(colour), 3.0);
    time.Line(x, t, viz::Palette(colour), 2.0, m);
    time.Scatter(x, t, viz::Palette(colour), 3.0);
    ++colour;
  }
  for (const auto& s : j["baseline_subset"]) {
    const std::string m = s["method"].get<std::string>();
    if (m != kOpenCv && m != kPcl) continue;
    const std::vector<double> x = {r.options.reference_noise};
    rec.Scatter(x, {s["recognition_rate"].get<double>()}, viz::Palette(colour), 6.0,
                m + " (subset)");
    time.Scatter(x, {std::max(1e-3, s["median_ms"].get<double>())}, viz::Palette(colour), 6.0,
                 m + " (subset)");
    ++colour;
  }
  rec.SetLimits(-0.1, r.options.noise_levels.back() + 0.1, 0.0, 1.05);

  viz::Panel& sweep = fig.panel(1, 0);
  sweep.SetTitle("detection time vs scene size |S|, |Rs| = 5% (reference noise)");
  sweep.SetLabels("|S| (scene surflets)", "CPU ms per detection");
  sweep.SetLogY(true);
  colour = 0;
  for (const char* m : {kSymmetric, kSymmetric2, kDrost, kOpenCv, kPcl}) {
    std::vector<double> x, y;
    for (const auto& s : j["sweep"]) {
      if (s["method"] != m) continue;
      x.push_back(s["median_scene_points"].get<double>());
      y.push_back(std::max(1e-3, s["median_ms"].get<double>()));
    }
    if (x.empty()) continue;
    if (x.size() > 1) sweep.Line(x, y, viz::Palette(colour), 2.0, m);
    sweep.Scatter(x, y, viz::Palette(colour), x.size() > 1 ? 3.0 : 6.0, x.size() > 1 ? "" : m);
    ++colour;
  }
  if (!r.sweep.empty()) {
    double xmax = 0;
    for (const PpfSweepRecord& s : r.sweep) xmax = std::max<double>(xmax, s.scene_points);
    sweep.Line({0.0, xmax}, {10.0, 10.0}, viz::kGrey, 1.0, "10 ms");
  }

  viz::Panel& ex = fig.panel(1, 1);
  ex.SetTitle(r.example_caption.empty() ? "example detection" : r.example_caption);
  if (r.example_depth.size() > 0 && !r.example_u.empty()) {
    const double h = static_cast<double>(r.example_depth.rows());
    double u0 = *std::min_element(r.example_u.begin(), r.example_u.end());
    double u1 = *std::max_element(r.example_u.begin(), r.example_u.end());
    double v0 = *std::min_element(r.example_v.begin(), r.example_v.end());
    double v1 = *std::max_element(r.example_v.begin(), r.example_v.end());
    const double margin = 0.4 * std::max(u1 - u0, v1 - v0) + 10;
    u0 = std::max(0.0, u0 - margin), v0 = std::max(0.0, v0 - margin);
    u1 = std::min<double>(r.example_depth.cols(), u1 + margin), v1 = std::min(h, v1 + margin);
    const int c0 = static_cast<int>(u0), c1 = static_cast<int>(u1), r0 = static_cast<int>(v0),
              r1 = static_cast<int>(v1);
    const Eigen::MatrixXf crop = r.example_depth.block(r0, c0, r1 - r0, c1 - c0);
    float lo = std::numeric_limits<float>::infinity(), hi = -lo;
    for (Eigen::Index k = 0; k < crop.size(); ++k) {
      if (std::isfinite(crop.data()[k]))
        lo = std::min(lo, crop.data()[k]), hi = std::max(hi, crop.data()[k]);
    }
    ex.Image(crop, c0, c1, h - r1, h - r0, lo, hi > lo ? hi : lo + 1);
    std::vector<double> y(r.example_v.size());
    for (std::size_t k = 0; k < y.size(); ++k) y[k] = h - r.example_v[k];
    ex.Scatter(r.example_u, y, viz::Color{1, 0.2, 0.2, 0.8}, 1.5, "model at the estimate");
    ex.SetLimits(c0, c1, h - r1, h - r0);
    ex.SetEqualAspect(true);
    ex.SetLabels("u (pixels)", "v (pixels, flipped)");
  }
  WriteFileAtomically(png_path, fig.EncodePng());
}

}  // namespace kg
