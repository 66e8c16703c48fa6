#include "bench/experiment/experiment.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <sstream>

#include "bench/experiment/distractor_set.h"
#include "bench/stats/sample_stats.h"
#include "runtime/arm/kuka_lwr4.h"
#include "runtime/common/error.h"

namespace kg {
namespace {

nlohmann::json SpreadJson(const Spread& s) {
  return {
      {"count", s.count}, {"median", s.median}, {"mean", s.mean}, {"p95", s.p95}, {"max", s.max}};
}

std::string Percent(double f) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.1f%%", 100.0 * f);
  return buf;
}

std::string RateLine(const std::string& name, const SuccessCount& c) {
  const Interval w = c.wilson();
  char buf[160];
  std::snprintf(buf, sizeof(buf), "  %-14s %8d %9d %8s   [%5.1f%%, %5.1f%%]\n", name.c_str(),
                c.episodes, c.successes, Percent(c.rate()).c_str(), 100.0 * w.low, 100.0 * w.high);
  return buf;
}

std::string SpreadLine(const std::string& name, const Spread& s, const char* unit) {
  char buf[160];
  std::snprintf(buf, sizeof(buf), "  %-28s %9.2f %9.2f %9.2f %9.2f  %s (n = %d)\n", name.c_str(),
                s.median, s.mean, s.p95, s.max, unit, s.count);
  return buf;
}

// Seeds the distractor draw from the episode's seed (an own generator, so
// that the episode's own draws stay those of an experiment without them).
constexpr unsigned kDistractorSeedMix = 0x5bd1e995u;

// The scene object whose position is nearest (on the table, xy) to X_WO.
int NearestObject(const Scene& scene, const Pose& X_WO) {
  int best = -1;
  double best_d = 0;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const double d = (scene.objects[i].X_WO.translation() - X_WO.translation()).head<2>().norm();
    if (best < 0 || d < best_d) {
      best = static_cast<int>(i);
      best_d = d;
    }
  }
  return best;
}

}  // namespace

Scene RandomReachableScene(const GraspPipeline& pipeline, const std::vector<std::string>& objects,
                           const ExperimentOptions& options, unsigned seed,
                           const std::vector<SceneObject>& distractors) {
  const ModelLibrary& library = pipeline.library();
  const ArmModel arm = KukaLwr4(options.episode.world.gripper.X_GF().inverse());
  const GraspSelector reachability(arm, options.scene.X_WB, options.episode.world.gripper,
                                   pipeline.options().selection);
  const TablePlane table_W(Eigen::Vector3d::UnitZ(),
                           Eigen::Vector3d(0.0, 0.0, options.scene.table.height));
  const Eigen::Matrix3Xf no_obstacles(3, 0);
  std::vector<SceneObject> scene_objects;
  std::vector<const ObjectModel*> models;
  for (const std::string& name : objects) {
    const int m = library.Find(name);
    KG_CHECK_ARG(m >= 0, "object '", name, "' is not in the model library");
    models.push_back(&library[m]);
    SceneObject o;
    o.name = name;
    o.geometry = *library[m].collision;
    o.symmetry = library[m].symmetry();
    scene_objects.push_back(o);
  }
  scene_objects.insert(scene_objects.end(), distractors.begin(), distractors.end());
  RandomSceneOptions scene_options = options.scene;
  scene_options.seed = seed;
  std::mt19937 rng(seed);
  try {
    return GenerateRandomScene(scene_objects, scene_options, [&](int i, const Pose& X_WO) {
      return i >= static_cast<int>(models.size()) ||
             reachability.Select(*models[i], X_WO, table_W, arm.home, no_obstacles, rng)
                 .selected.has_value();
    });
  } catch (const ArgumentError&) {
    // Hardly any pose of the reach region has a reachable grasp (a flat
    // plate's): place without the filter and let the pipeline find out.
    return GenerateRandomScene(scene_objects, scene_options);
  }
}

Spread SpreadOf(std::vector<double> values) {
  Spread s;
  s.count = static_cast<int>(values.size());
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  s.median = Median(values);
  s.mean = Mean(values);
  s.p95 = NearestRankPercentile(values, 0.95);
  s.max = values.back();
  return s;
}

bool ExperimentOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  std::string why;
  if (objects.empty()) return fail("objects must not be empty");
  if (trials < 1) return fail("trials must be at least 1");
  if (!(push_fraction >= 0.0 && push_fraction <= 1.0))
    return fail("push_fraction must be in [0, 1]");
  if (distractors < 0) return fail("distractors must not be negative");
  if (!scene.IsValid(&why)) return fail("scene: " + why);
  if (!episode.IsValid(&why)) return fail("episode: " + why);
  for (const auto& [kind, rate] : faults.rates) {
    if (!(rate >= 0.0 && rate <= 1.0)) return fail("fault rates must be in [0, 1]");
  }
  return true;
}

int ExperimentSummary::total_safety_violations() const {
  int n = 0;
  for (const int v : safety_violations) n += v;
  return n;
}

std::string ExperimentSummary::Table() const {
  std::ostringstream s;
  s << "success rate (95% Wilson interval)\n"
    << "  object         episodes successes     rate   interval\n";
  for (const auto& [name, c] : per_object) s << RateLine(name, c);
  s << RateLine("all", total);
  if (pushed.episodes > 0) s << RateLine("pushed", pushed);
  if (with_distractors.episodes > 0) {
    s << RateLine("w/ distractors", with_distractors)
      << "distractors (unknown objects beside the target)  placed     named   grasped\n";
    for (const auto& [name, c] : per_distractor) {
      char buf[128];
      std::snprintf(buf, sizeof(buf), "  %-46s %6d %9d %9d\n", name.c_str(), c.placed, c.named,
                    c.grasped);
      s << buf;
    }
    s << "  detections of a known object at a distractor: " << distractors_named
      << "; grasps of a distractor: " << distractor_grasps << "\n";
  }
  s << "failure causes\n";
  for (const auto& [cause, n] : failure_causes) {
    char buf[96];
    std::snprintf(buf, sizeof(buf), "  %-26s %5d\n", cause.c_str(), n);
    s << buf;
  }
  s << "detection accuracy: " << detections_correct << " of " << detections
    << " target detections correct (" << Percent(detection_accuracy()) << ")\n";
  std::map<std::pair<std::string, std::string>, int>
      confusions;  // (object, detected as) -> episodes
  for (const EpisodeRecord& e : episodes) {
    if (e.detected && e.detected_object != e.object) ++confusions[{e.object, e.detected_object}];
  }
  for (const auto& [pair, n] : confusions) {
    s << "  " << pair.first << " detected as " << pair.second << ": " << n << " episode(s)\n";
  }
  s << "time per stage                  median      mean       p95       max\n"
    << SpreadLine("capture (not in latency)", capture_ms, "ms")
    << SpreadLine("segmentation", segmentation_ms, "ms")
    << SpreadLine("detection", detection_ms, "ms") << SpreadLine("selection", selection_ms, "ms")
    << SpreadLine("perception-to-motion latency", perception_ms, "ms")
    << SpreadLine("  same, thread CPU time", perception_cpu_ms, "ms")
    << SpreadLine("reach (simulated)", reach_s, "s")
    << SpreadLine("close (simulated)", close_s, "s") << SpreadLine("lift (simulated)", lift_s, "s")
    << SpreadLine("hold (simulated)", hold_s, "s")
    << SpreadLine("episode wall clock", episode_wall_s, "s");
  if (!faults.empty()) {
    s << "faults            injected  fired  recovered     rate  safe ends  failure causes\n";
    for (const auto& [name, t] : faults) {
      char line[160];
      std::snprintf(line, sizeof(line), "  %-17s %7d %6d %10d %8s %10d  ", name.c_str(), t.episodes,
                    t.fired, t.recovered, Percent(t.recovery_rate()).c_str(), t.safe_ends);
      s << line;
      std::string causes;
      for (const auto& [cause, n] : t.failure_causes) {
        causes += (causes.empty() ? "" : ", ") + cause + " " + std::to_string(n);
      }
      s << (causes.empty() ? "-" : causes) << "\n";
    }
  }
  s << "safety invariants: " << total_safety_violations() << " violation(s) in " << safety_checks
    << " checks (";
  for (int i = 0; i < kNumSafetyInvariants; ++i) {
    s << (i ? ", " : "") << ToString(static_cast<SafetyInvariant>(i)) << " "
      << safety_violations[i];
  }
  s << "); arm at rest after " << episodes_at_rest << " of " << total.episodes << " episodes\n";
  char buf[96];
  std::snprintf(buf, sizeof(buf), "total wall clock %.1f s\n", wall_s);
  s << buf;
  return s.str();
}

std::string ExperimentSummary::ToJson(const ExperimentOptions& options) const {
  nlohmann::json per = nlohmann::json::object();
  for (const auto& [name, c] : per_object) {
    per[name] = {{"episodes", c.episodes},
                 {"successes", c.successes},
                 {"success_rate", c.rate()},
                 {"wilson_95", {c.wilson().low, c.wilson().high}}};
  }
  nlohmann::json summary = {{"episodes", total.episodes},
                            {"successes", total.successes},
                            {"success_rate", total.rate()},
                            {"wilson_95", {total.wilson().low, total.wilson().high}},
                            {"per_object", per},
                            {"failure_causes", failure_causes},
                            {"detections", detections},
                            {"detections_correct", detections_correct},
                            {"detection_accuracy", detection_accuracy()},
                            {"pushed_episodes", pushed.episodes},
                            {"pushed_successes", pushed.successes},
                            {"median_perception_ms", perception_ms.median},
                            {"max_perception_ms", perception_ms.max},
                            {"median_perception_cpu_ms", perception_cpu_ms.median},
                            {"stages",
                             {{"capture_ms", SpreadJson(capture_ms)},
                              {"segmentation_ms", SpreadJson(segmentation_ms)},
                              {"detection_ms", SpreadJson(detection_ms)},
                              {"selection_ms", SpreadJson(selection_ms)},
                              {"perception_ms", SpreadJson(perception_ms)},
                              {"perception_cpu_ms", SpreadJson(perception_cpu_ms)},
                              {"reach_s", SpreadJson(reach_s)},
                              {"close_s", SpreadJson(close_s)},
                              {"lift_s", SpreadJson(lift_s)},
                              {"hold_s", SpreadJson(hold_s)},
                              {"episode_wall_s", SpreadJson(episode_wall_s)}}},
                            {"wall_s", wall_s},
                            {"seed", options.seed},
                            {"objects", options.objects},
                            {"push_fraction", options.push_fraction},
                            {"camera_noise", options.episode.camera.noise.enabled},
                            {"distractors_per_episode", options.distractors},
                            {"distractor_episodes", with_distractors.episodes},
                            {"distractor_episode_successes", with_distractors.successes},
                            {"distractors_named", distractors_named},
                            {"distractor_grasps", distractor_grasps}};
  nlohmann::json per_distractor_json = nlohmann::json::object();
  for (const auto& [name, c] : per_distractor) {
    per_distractor_json[name] = {{"placed", c.placed}, {"named", c.named}, {"grasped", c.grasped}};
  }
  summary["per_distractor"] = per_distractor_json;
  nlohmann::json fault_json = nlohmann::json::object();
  for (const auto& [name, t] : faults) {
    fault_json[name] = {{"episodes", t.episodes},   {"fired", t.fired},
                        {"recovered", t.recovered}, {"recovery_rate", t.recovery_rate()},
                        {"safe_ends", t.safe_ends}, {"failure_causes", t.failure_causes}};
  }
  nlohmann::json violations = nlohmann::json::object();
  for (int i = 0; i < kNumSafetyInvariants; ++i) {
    violations[ToString(static_cast<SafetyInvariant>(i))] = safety_violations[i];
  }
  summary["faults"] = {{"spec", options.faults.empty() ? "" : options.faults.ToString()},
                       {"per_kind", fault_json}};
  summary["safety"] = {{"violations", total_safety_violations()},
                       {"per_invariant", violations},
                       {"checks", safety_checks},
                       {"episodes_at_rest", episodes_at_rest}};
  auto names = [](const std::vector<FaultKind>& kinds) {
    std::vector<std::string> out;
    for (const FaultKind k : kinds) out.push_back(ToString(k));
    return out;
  };
  nlohmann::json eps = nlohmann::json::array();
  for (const EpisodeRecord& e : episodes) {
    nlohmann::json stages = nlohmann::json::array();
    for (const StageRecord& st : e.stages) {
      stages.push_back({{"state", ToString(st.state)},
                        {"wall_ms", st.wall_ms},
                        {"sim_s", st.clock_s},
                        {"failed", st.failed},
                        {"detail", st.detail}});
    }
    eps.push_back({{"index", e.index},
                   {"object", e.object},
                   {"seed", e.seed},
                   {"pushed", e.pushed},
                   {"success", e.success},
                   {"cause", ToString(e.cause)},
                   {"detail", e.detail},
                   {"detected_object", e.detected_object},
                   {"detection_correct", e.detection_correct},
                   {"translation_error_m", e.translation_error},
                   {"axis_error_rad", e.axis_error},
                   {"perception_ms", e.perception_ms},
                   {"perception_cpu_ms", e.perception_cpu_ms},
                   {"segmentation_ms", e.segmentation_ms},
                   {"detection_ms", e.detection_ms},
                   {"selection_ms", e.selection_ms},
                   {"reach_s", e.reach_s},
                   {"push_deflection_m", e.push_deflection},
                   {"wall_s", e.wall_s},
                   {"faults", names(e.faults)},
                   {"faults_fired", names(e.faults_fired)},
                   {"fault_log", e.fault_log},
                   {"attempts", e.attempts},
                   {"frames_retried", e.frames_retried},
                   {"target_checks", e.target_checks},
                   {"replans", e.replans},
                   {"commands_refused", e.commands_refused},
                   {"safety_violations", e.safety.total()},
                   {"first_safety_violation", e.safety.first},
                   {"ended_at_rest", e.ended_at_rest},
                   {"distractors", e.distractors},
                   {"distractors_named", e.distractors_named},
                   {"grasped_distractor", e.grasped_distractor},
                   {"stages", stages}});
  }
  return nlohmann::json({{"summary", summary}, {"episodes", eps}}).dump(2);
}

ExperimentEpisode DrawExperimentEpisode(const ExperimentOptions& options, int k) {
  KG_CHECK_ARG(!options.objects.empty(), "no objects");
  KG_CHECK_ARG(k >= 0, "episode index must not be negative, got ", k);
  std::seed_seq seq{options.seed, static_cast<unsigned>(k)};
  ExperimentEpisode e;
  e.rng.seed(seq);
  e.object = options.objects[k % options.objects.size()];
  e.seed = static_cast<unsigned>(e.rng());
  e.pushed = std::uniform_real_distribution<double>(0.0, 1.0)(e.rng) < options.push_fraction;
  return e;
}

ExperimentSummary RunExperiment(GraspPipeline& pipeline, const ExperimentOptions& options,
                                const ExperimentProgress& progress) {
  std::string why;
  KG_CHECK_ARG(options.IsValid(&why), "invalid ExperimentOptions: ", why);
  const ModelLibrary& library = pipeline.library();
  for (const std::string& name : options.objects) {
    KG_CHECK_ARG(library.Find(name) >= 0, "object '", name, "' is not in the model library");
  }
  std::optional<DistractorSet> distractor_set;
  if (options.distractors > 0) {
    distractor_set.emplace(library);
    KG_CHECK_ARG(options.distractors <= distractor_set->size(),
                 "distractors: ", options.distractors, " asked, ", distractor_set->size(),
                 " unknown objects available");
  }
  const auto wall0 = std::chrono::steady_clock::now();
  ExperimentSummary sum;
  for (FailureCause c : AllFailureCauses()) sum.failure_causes[ToString(c)] = 0;
  std::vector<double> capture, seg, det, sel, perc, perc_cpu, reach, close, lift, hold, wall;
  for (int k = 0; k < options.trials; ++k) {
    ExperimentEpisode setup = DrawExperimentEpisode(options, k);
    std::mt19937& rng = setup.rng;
    EpisodeRecord rec;
    rec.index = k;
    rec.object = setup.object;
    rec.seed = setup.seed;
    rec.pushed = setup.pushed;
    std::vector<SceneObject> distractors;
    if (distractor_set) {
      std::mt19937 draw(rec.seed ^ kDistractorSeedMix);
      distractors = distractor_set->Draw(options.distractors, draw);
      for (const SceneObject& d : distractors) rec.distractors.push_back(d.name);
    }
    const Scene scene =
        RandomReachableScene(pipeline, {rec.object}, options, rec.seed, distractors);
    SimEpisodeOptions episode = options.episode;
    if (rec.pushed) episode.push = options.push;
    if (!options.faults.empty()) {
      // The faults' own stream: the episode's other draws are those of a fault-free run.
      std::seed_seq fault_seq{options.seed, static_cast<unsigned>(k), 0xFA17u};
      std::mt19937 fault_rng(fault_seq);
      episode.faults = DrawFaults(options.faults, fault_rng);
      episode.fault_seed = static_cast<unsigned>(fault_rng());
    }
    rec.faults = episode.faults;
    const SimEpisodeResult r = RunSimEpisode(scene, pipeline, episode, rng);

    const EpisodeResult& p = r.pipeline;
    rec.success = r.success;
    rec.cause = r.cause;
    rec.detail = r.detail;
    rec.detected = p.target >= 0;
    if (rec.detected) rec.detected_object = p.perception.detections[p.target].object;
    rec.stages = p.stages;
    rec.detection_correct = r.detection_correct;
    rec.translation_error = r.translation_error;
    rec.axis_error = r.axis_error;
    rec.capture_ms = p.capture_ms;
    rec.segmentation_ms = p.perception.segmentation_ms;
    rec.detection_ms = p.perception.detection_ms;
    rec.selection_ms = p.perception_ms - rec.segmentation_ms - rec.detection_ms;
    rec.perception_ms = p.perception_ms;
    rec.perception_cpu_ms = p.perception_cpu_ms;
    auto sim_s = [&](EpisodeState s) { return p.ClockSeconds(s); };
    rec.reach_s = sim_s(EpisodeState::kReach);
    rec.close_s = sim_s(EpisodeState::kClose);
    rec.lift_s = sim_s(EpisodeState::kLift);
    rec.hold_s = sim_s(EpisodeState::kHold);
    rec.push_deflection = r.push_deflection;
    rec.wall_s = r.wall_s;
    rec.faults_fired = r.faults_fired;
    rec.fault_log = r.fault_log;
    rec.attempts = p.attempts;
    rec.frames_retried = p.frames_retried;
    rec.target_checks = p.target_checks;
    rec.replans = p.replans;
    rec.commands_refused = p.commands_refused;
    rec.safety = p.safety;
    rec.ended_at_rest = r.ended_at_rest;
    for (int i = 0; i < kNumSafetyInvariants; ++i)
      sum.safety_violations[i] += p.safety.violations[i];
    sum.safety_checks += p.safety.checks;
    sum.episodes_at_rest += r.ended_at_rest;
    for (const FaultKind f : rec.faults) {
      FaultTally& t = sum.faults[ToString(f)];
      ++t.episodes;
      if (std::find(rec.faults_fired.begin(), rec.faults_fired.end(), f) == rec.faults_fired.end())
        continue;
      ++t.fired;
      if (rec.success) {
        ++t.recovered;
      } else {
        ++t.failure_causes[ToString(rec.cause)];
        t.safe_ends += r.ended_at_rest && p.safety.total() == 0;
      }
    }
    if (!distractors.empty()) {
      for (const ObjectDetection& d : p.perception.detections) {
        const int i = NearestObject(scene, d.X_WO);
        if (i < 1) continue;
        ++rec.distractors_named;
        ++sum.per_distractor[scene.objects[i].name].named;
      }
      rec.grasped_distractor = p.grasp.has_value() && r.true_object >= 1;
      if (rec.grasped_distractor) ++sum.per_distractor[r.true_name].grasped;
      for (const std::string& name : rec.distractors) ++sum.per_distractor[name].placed;
      ++sum.with_distractors.episodes;
      sum.with_distractors.successes += rec.success;
      sum.distractors_named += rec.distractors_named;
      sum.distractor_grasps += rec.grasped_distractor;
    }

    SuccessCount& per = sum.per_object[rec.object];
    ++per.episodes;
    ++sum.total.episodes;
    per.successes += rec.success;
    sum.total.successes += rec.success;
    if (rec.pushed) {
      ++sum.pushed.episodes;
      sum.pushed.successes += rec.success;
    }
    if (!rec.success) ++sum.failure_causes[ToString(rec.cause)];
    sum.detections += rec.detected;
    sum.detections_correct += rec.detected && rec.detection_correct;
    capture.push_back(rec.capture_ms);
    if (p.Stage(EpisodeState::kPerceive)) {
      seg.push_back(rec.segmentation_ms);
      det.push_back(rec.detection_ms);
    }
    if (p.Stage(EpisodeState::kSelect)) {
      sel.push_back(rec.selection_ms);
      perc.push_back(rec.perception_ms);
      perc_cpu.push_back(rec.perception_cpu_ms);
    }
    if (p.Stage(EpisodeState::kReach)) reach.push_back(rec.reach_s);
    if (p.Stage(EpisodeState::kClose)) close.push_back(rec.close_s);
    if (p.Stage(EpisodeState::kLift)) lift.push_back(rec.lift_s);
    if (p.Stage(EpisodeState::kHold)) hold.push_back(rec.hold_s);
    wall.push_back(rec.wall_s);
    sum.episodes.push_back(rec);
    if (progress) progress(k + 1, options.trials, rec);
  }
  sum.capture_ms = SpreadOf(capture);
  sum.segmentation_ms = SpreadOf(seg);
  sum.detection_ms = SpreadOf(det);
  sum.selection_ms = SpreadOf(sel);
  sum.perception_ms = SpreadOf(perc);
  sum.perception_cpu_ms = SpreadOf(perc_cpu);
  sum.reach_s = SpreadOf(reach);
  sum.close_s = SpreadOf(close);
  sum.lift_s = SpreadOf(lift);
  sum.hold_s = SpreadOf(hold);
  sum.episode_wall_s = SpreadOf(wall);
  sum.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return sum;
}

}  // namespace kg
