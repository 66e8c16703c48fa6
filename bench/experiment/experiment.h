#pragma once
// The success-rate experiment: N randomised simulated episodes (object pose,
// camera noise, optionally a push on the arm mid-reach), one object per
// episode cycling through the list, with statistics: success rate per
// object with 95% Wilson intervals, failure causes, detection accuracy and
// time per stage.
//
// Episode k uses the seed mix(seed, k): it places the object (uniform over
// the reach region, any yaw, where at least one of its grasps is reachable
// at its true pose; see RandomReachableScene), seeds the camera noise, the
// push and the pipeline's IK. With `distractors` > 0 (the mixed-scene
// experiment) that many unknown objects (distractor_set.h, drawn with a
// generator seeded from the episode's seed) stand beside the target,
// placed after it without the reachability test; the summary counts the
// detections of a known object at a distractor and the grasps selected on
// one (the pipeline must make none).

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "bench/experiment/wilson_interval.h"
#include "runtime/pipeline/grasp_pipeline.h"
#include "sim/episode/fault_rates.h"
#include "sim/episode/sim_episode.h"
#include "sim/scene/random_scene.h"

namespace kg {

struct ExperimentOptions {
  std::vector<std::string>
      objects;                 // episode k grasps objects[k % size]; each must be in the library
  int trials = 20;             // episodes (>= 1)
  unsigned seed = 1;           // the experiment's seed
  double push_fraction = 0.0;  // fraction of episodes (drawn per episode) with a push mid-reach
  PushOptions push;            // the push of those episodes
  RandomSceneOptions scene;    // table, arm base at the table top, reach region
  SimEpisodeOptions episode;   // physics at 1 kHz, camera noise on, ground-truth tolerances
  FaultRates faults;           // faults injected (drawn per episode); none by default
  int distractors = 0;         // unknown objects beside the target per episode (>= 0)

  bool IsValid(std::string* error) const;
};

// One episode, as the summary keeps it.
struct EpisodeRecord {
  int index = 0;
  std::string object;
  unsigned seed = 0;
  bool pushed = false;
  bool success = false;
  FailureCause cause = FailureCause::kNone;
  std::string detail;
  bool detected = false;        // the pipeline chose a target detection
  std::string detected_object;  // the model of that detection (empty when none)
  bool detection_correct = false;
  double translation_error = 0;                                                    // m
  double axis_error = 0;                                                           // rad
  double capture_ms = 0, segmentation_ms = 0, detection_ms = 0, selection_ms = 0;  // wall clock
  double perception_ms = 0;      // segmentation + detection + selection
  double perception_cpu_ms = 0;  // the same, CPU time of the pipeline's thread
  double reach_s = 0, close_s = 0, lift_s = 0, hold_s = 0;  // simulated seconds (0: not reached)
  double push_deflection = 0;                               // m
  double wall_s = 0;
  std::vector<StageRecord> stages;      // every state the episode went through, in order
  std::vector<FaultKind> faults;        // injected in this episode
  std::vector<FaultKind> faults_fired;  // of those, the ones that took effect
  std::vector<std::string> fault_log;   // what each did
  int attempts = 0, frames_retried = 0, target_checks = 0, replans = 0, commands_refused = 0;
  SafetyReport safety;                   // the pipeline's safety monitor
  bool ended_at_rest = false;            // the arm came to rest after the episode
  std::vector<std::string> distractors;  // unknown objects beside the target (scene order)
  int distractors_named = 0;             // detections of a known object nearest a distractor
  bool grasped_distractor = false;       // the selected grasp's target was a distractor
};

// What the episodes with one fault kind came to.
struct FaultTally {
  int episodes = 0;   // the fault was injected
  int fired = 0;      // it took effect
  int recovered = 0;  // of those, the episode still succeeded
  int safe_ends = 0;  // of those that failed: the arm at rest, no safety violation
  std::map<std::string, int> failure_causes;  // of those that failed
  double recovery_rate() const { return fired > 0 ? static_cast<double>(recovered) / fired : 0.0; }
};

// What became of one kind of distractor over the experiment.
struct DistractorCount {
  int placed = 0;   // times it stood on the table
  int named = 0;    // detections of a known object nearest it
  int grasped = 0;  // grasps selected on it
};

// Order statistics of one measured quantity.
struct Spread {
  int count = 0;
  double median = 0, mean = 0, p95 = 0, max = 0;
};
Spread SpreadOf(std::vector<double> values);

struct SuccessCount {
  int episodes = 0;
  int successes = 0;
  double rate() const { return episodes > 0 ? static_cast<double>(successes) / episodes : 0.0; }
  Interval wilson() const { return WilsonInterval(successes, episodes); }
};

struct ExperimentSummary {
  SuccessCount total;
  std::map<std::string, SuccessCount> per_object;
  std::map<std::string, int> failure_causes;  // every cause, zeros included
  int detections = 0;                         // episodes whose pipeline chose a target detection
  int detections_correct = 0;                 // of those, right object and pose within tolerance
  SuccessCount pushed;                        // episodes with a push
  SuccessCount with_distractors;              // episodes with distractors
  int distractors_named = 0;                  // detections of a known object at a distractor
  int distractor_grasps = 0;                  // grasps selected on a distractor: must be 0
  std::map<std::string, DistractorCount> per_distractor;
  // Per stage: wall milliseconds of perception, simulated seconds of motion.
  Spread capture_ms, segmentation_ms, detection_ms, selection_ms, perception_ms, perception_cpu_ms;
  Spread reach_s, close_s, lift_s, hold_s, episode_wall_s;
  double wall_s = 0;
  std::vector<EpisodeRecord> episodes;
  std::map<std::string, FaultTally> faults;  // per fault kind injected (empty without faults)
  std::array<int, kNumSafetyInvariants> safety_violations{};  // summed over the episodes
  std::int64_t safety_checks = 0;                             // control steps checked, summed
  int episodes_at_rest = 0;  // the arm came to rest after the episode

  int total_safety_violations() const;

  double detection_accuracy() const {
    return detections > 0 ? static_cast<double>(detections_correct) / detections : 0.0;
  }
  // The summary table (multi-line text).
  std::string Table() const;
  // JSON text: {"summary": {episodes, successes, success_rate, wilson_95, per_object,
  // failure_causes, detection_accuracy, median_perception_ms, stages, ...}, "episodes": [...]}.
  std::string ToJson(const ExperimentOptions& options) const;
};

// The draws that set episode k of the experiment up: its object
// (objects[k % size]), its seed (the scene's placement and camera noise) and
// whether it is pushed, from a generator seeded by (options.seed, k); the
// generator then feeds the episode (push direction, the pipeline's IK).
// A run of the episodes elsewhere (over ROS) draws them the same way.
struct ExperimentEpisode {
  std::string object;
  unsigned seed = 0;
  bool pushed = false;
  std::mt19937 rng;  // continues into the episode
};
// Throws kg::ArgumentError for an empty object list or a negative k.
ExperimentEpisode DrawExperimentEpisode(const ExperimentOptions& options, int k);

// A random scene of `objects` (names in the pipeline's library) on the
// experiment's table, placed where at least one grasp of each object is
// reachable at its true pose (the pipeline's selection rules, arm at home);
// when no such pose turns up in RandomSceneOptions::max_attempts draws, the
// objects are placed without that filter (the episode then usually ends in
// "no reachable grasp", and counts as a failure). Throws kg::ArgumentError
// for an object missing from the library or one that fits nowhere.
// `distractors` (geometry loaded) are placed after them, anywhere in the
// reach region.
Scene RandomReachableScene(const GraspPipeline& pipeline, const std::vector<std::string>& objects,
                           const ExperimentOptions& options, unsigned seed,
                           const std::vector<SceneObject>& distractors = {});

// Called after each episode with the count done so far.
using ExperimentProgress = std::function<void(int done, int total, const EpisodeRecord& last)>;

// Runs the experiment with `pipeline` (its arm base must be options.scene.X_WB).
// Throws kg::ArgumentError for invalid options or an object missing from the library.
ExperimentSummary RunExperiment(GraspPipeline& pipeline, const ExperimentOptions& options,
                                const ExperimentProgress& progress = {});

}  // namespace kg
