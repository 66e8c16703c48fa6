#pragma once
// One grasping episode in simulation: the scene's MuJoCo world and
// simulated Xtion behind the hardware interfaces, the pipeline run against
// them, and the ground truth the simulation knows and the pipeline does not
// (where the objects really are, whether the object really came up).
//
// Ground truth and the final failure cause: the pipeline's own verdict is
// checked against physics and, where the simulation knows better, replaced:
//   - a pipeline success whose object did not rise by lifted_fraction x the
//     selected grasp's lift height, is not between the fingers, or still
//     touches the table (a plate pivoting about a rim pinch, its far edge
//     dragging) is a slip;
//   - a failure after selection whose target detection was wrong (another
//     object, or a pose outside the detection tolerances) is a wrong detection;
//   - a "wrong detection" of a correctly detected object that was pushed away
//     (moved_tolerance) before the fingers closed, or while the robot touched
//     the table, is a collision before closing.
// The detection is judged against where the object was when the frame the
// executed grasp came from was taken (a re-perception after a push or a
// missed grasp sees it elsewhere).
//
// Faults (SimEpisodeOptions::faults, see fault_injector.h) are injected in
// the simulated camera, world, arm and gripper only. After the pipeline
// returns, the arm is left for rest_check_time under its last command and
// must come to rest (ended_at_rest).

#include <optional>
#include <random>
#include <string>

#include "runtime/pipeline/grasp_pipeline.h"
#include "sim/camera/sim_camera.h"
#include "sim/episode/fault_injector.h"
#include "sim/episode/fault_kind.h"
#include "sim/episode/sim_clock.h"
#include "sim/physics/sim_world_options.h"
#include "sim/scene/scene.h"

namespace kg {

// A push on the gripper some time after the reach begins.
struct PushOptions {
  double delay = 0.8;      // s after the reach begins
  double duration = 0.15;  // s
  double force = 250.0;    // N, horizontal, in a direction drawn from the episode's rng
};

struct SimEpisodeOptions {
  SimWorldOptions world = [] {  // physics stepped at the 1 kHz control rate
    SimWorldOptions o;
    o.timestep = 0.001;
    return o;
  }();
  SimCameraOptions camera;          // Xtion PRO with its noise model on
  double settle_time = 0.2;         // s of physics before the camera frame (objects at rest)
  std::optional<PushOptions> push;  // none: no push
  // Ground truth.
  double lifted_fraction = 0.9;   // the object must rise by this fraction of the lift height
  double axis_tolerance = 0.087;  // rad (5 deg): detected vs true object axis (symmetric objects)
  double translation_tolerance_rel =
      0.05;  // x diameter: detected vs true origin (symmetric objects)
  double add_tolerance_rel =
      0.1;  // x diameter: mean model-point distance (objects without symmetry)
  double moved_tolerance = 0.01;  // m the target may move before closing
  // Faults.
  std::vector<FaultKind> faults;  // injected in this episode (none: a fault-free episode)
  FaultOptions fault_options;     // their sizes and timings
  unsigned fault_seed = 0;        // seeds the faults' draws (not the pipeline's rng)
  int fault_object = 0;           // scene object the object faults act on
  // The end state.
  double rest_check_time = 0.3;  // s the arm is left under its last command after the episode
  double rest_speed = 0.02;      // rad/s: the largest joint speed then for "at rest"

  bool IsValid(std::string* error) const;
};

struct SimEpisodeResult {
  EpisodeResult pipeline;                    // what the pipeline did and said
  bool success = false;                      // pipeline success confirmed by physics
  FailureCause cause = FailureCause::kNone;  // after the ground-truth checks
  std::string detail;                        // one line
  int true_object = -1;   // scene object the pipeline targeted (nearest to its detection), or -1
  std::string true_name;  // its name
  bool detection_correct = false;  // right object, pose within tolerance
  double translation_error = 0;    // m, detected vs true origin (snapped pose)
  double axis_error = 0;           // rad, detected vs true z axis
  double object_rise = 0;  // m, rise of the target's point at the grasp centre, end minus start
  bool object_on_table = false;      // the target touches the table at the end
  double moved_before_close = 0;     // m the target moved before the fingers closed
  bool robot_table_contact = false;  // the arm or gripper touched the table during the episode
  double push_deflection = 0;        // m, largest tool deflection the push caused (0 without one)
  std::vector<FaultKind> faults_fired;  // of options.faults, those that took effect
  std::vector<std::string> fault_log;   // what each fault did, one line each
  bool ended_at_rest = false;           // the arm came to rest after the episode
  double final_joint_speed = 0;         // rad/s, largest joint speed at the end of the rest check
  double sim_time = 0;                  // s of simulated time
  double wall_s = 0;                    // s of wall-clock time, world building included
};

// Runs one episode. `scene` must have its objects' geometry loaded; the
// pipeline's library must hold every object of the scene and its arm base
// must be scene.X_WB. `rng` feeds the push direction and the pipeline's IK.
// Throws kg::ArgumentError for invalid options.
SimEpisodeResult RunSimEpisode(const Scene& scene, GraspPipeline& pipeline,
                               const SimEpisodeOptions& options, std::mt19937& rng,
                               const StageCallback& on_stage = {});

}  // namespace kg
