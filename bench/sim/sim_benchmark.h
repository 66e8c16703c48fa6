#pragma once
// `kgrasp bench sim`: figures of the simulated hardware on a bench scene
// (tapered cup, mug and soda can on the table in front of the arm):
//   physics  the real-time factor of the MuJoCo world (single-threaded: one
//            core) with the arm holding still, the arm moving (joint
//            sinusoids) and a grasp-and-lift trial of the cup;
//   camera   the 640 x 480 frame time, one thread, noise on;
//   IK       the limit-aware solver's time, success and accuracy on random
//            reachable poses (FK of random joint vectors inside the limits,
//            solved from home), against orocos KDL's LMA solver (which
//            ignores joint limits); FK and Jacobian times.

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "viz/figure.h"

namespace kg {

struct SimBenchOptions {
  int ik_poses = 500;                  // random reachable poses of the IK figures (>= 1)
  int camera_frames = 20;              // frames timed (>= 1), after one warm-up frame
  double physics_seconds = 10.0;       // simulated seconds of the idle and moving scenarios (> 0)
  int kinematics_repetitions = 20000;  // FK and Jacobian evaluations timed (>= 1)
  unsigned seed = 1;                   // of the random poses and the trial's IK restarts

  bool IsValid(std::string* error) const;
};

struct SimBenchResult {
  SimBenchOptions options;
  // Physics.
  double physics_timestep_s = 0;
  double realtime_factor_idle = 0;  // simulated s per wall s
  double realtime_factor_motion = 0;
  double realtime_factor_trial = 0;
  double steps_per_second_idle = 0;
  std::string grasp_trial_outcome;  // ToString(GraspOutcome)
  double grasp_trial_object_rise_m = 0;
  long long grasp_trial_warnings = 0;  // MuJoCo warnings raised in the trial's world
  // Camera.
  int camera_width = 0, camera_height = 0;  // pixels
  long long camera_valid_points = 0;        // returns in the last frame
  std::vector<double> camera_frame_ms;      // (camera_frames) wall time per frame
  // IK, per pose in the order drawn.
  std::vector<double> ik_ms, kdl_lma_ms;  // (ik_poses) wall time per solve
  int ik_successes = 0, ik_limit_violations = 0;
  double ik_max_position_error_m = 0, ik_max_orientation_error_rad = 0;  // over the successes
  int kdl_lma_successes = 0, kdl_lma_limit_violations = 0;
  double fk_us = 0, jacobian_us = 0;  // mean per evaluation

  double realtime_factor() const;  // the smallest of the three scenarios
};

// Called at the start of each part: "physics", "camera", "kinematics".
using SimBenchProgress = std::function<void(const std::string& part)>;

// Runs the benchmark. Throws kg::ArgumentError for invalid options.
SimBenchResult RunSimBenchmark(const SimBenchOptions& options,
                               const SimBenchProgress& progress = nullptr);

// The figures as one JSON object: physics_* (realtime factors, timestep,
// steps/s), grasp_trial_*, camera_* (frame ms mean and median, valid points,
// size), ik_* (mean, median and p95 ms, success rate, errors, violations),
// kdl_lma_*, ik_time_ratio_vs_kdl_lma, fk_us, jacobian_us.
nlohmann::json SimBenchJson(const SimBenchResult& result);

// The summary lines the CLI prints.
std::vector<std::string> SimBenchReport(const SimBenchResult& result);

// The real-time factors against the 10x goal and the distributions of the
// IK solve times (1000 x 420 pixels).
viz::Figure SimBenchFigure(const SimBenchResult& result);

}  // namespace kg
