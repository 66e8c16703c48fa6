#pragma once
// The grasping pipeline, one episode at a time, as a small explicit state
// machine over the hardware interfaces (Camera, Arm, Gripper) and a
// ControlClock:
//
//   perceive -> select -> reach -> verify -> reach -> close -> lift -> hold
//            -> succeeded
//   a missed grasp or a slip -> recover -> perceive (up to max_attempts)
//   any state -> failed, with exactly one cause:
//
//   perceive  capture a frame (a dropped frame, one with no returns or with
//             more than 1 - min_valid_fraction of its pixels missing is
//             captured again, up to max_capture_attempts); segment the table
//             top; detect every cluster against every model; a frame that
//             shows no table, no cluster or no match is taken again (up to
//             max_capture_attempts frames).
//                                 no usable frame | no cluster | no detection
//   select    grasps of the best detection in W, the paper's rule plus
//             table, clutter and reachability checks; falls back to the next
//             detection.                                  no reachable grasp
//   reach     the reach generator (CDS, or the line baseline) integrated in
//             the grasp frame at the control rate, each target mapped to
//             joints by one warm-started, limit-respecting IK solve; a
//             measured tool pose far from the reference (a push) replaces
//             the reference, so the motion continues from where the arm is.
//             IK failure (target not tracked, timeout) | collision before
//             closing (deflected on the final approach, or stopped short)
//   verify    where the reference enters the final approach, the arm waits
//             for a new frame and the target is found again (the same model,
//             nearest to where it was); when it moved more than
//             verify_move_threshold the grasp is selected again at its new
//             pose and the reach continues from where the arm is.
//                                     no detection | no reachable grasp
//   close     fingers to zero at the grip force until they stop; the width
//             they stop at must match the grasp's.  wrong detection (retried)
//   lift      straight up in W by the selected grasp's lift height (its
//             LiftRule). The object may turn in the fingers as it comes up
//             (a plate pinched at its rim swings down to hang from it), so
//             the fingers may close further; they must not meet. slip (retried)
//   hold      still for hold_time; the fingers must stay where they were
//             at the top (closing further: the object slides out). slip (retried)
//   recover   fingers open, the tool backs off straight up by retreat_height;
//             then a new attempt from perceive.                   IK failure
//
// Every joint command is limited to command_speed_fraction of the arm's
// joint speeds per control period, then goes through the SafetyMonitor: a command that would
// leave the LWR 4 ranges or speeds, or put the gripper or arm below the
// perceived table, is not sent (safety stop); the measured joints, speeds
// and grip force are checked after each period. A command the arm refuses
// is sent again each period; refused for longer than
// command_refusal_timeout, the episode ends (arm refused commands) with the
// arm holding its last accepted command.
//
// The grip is judged by the finger width, not only by Gripper::holding():
// a thin wall (a rim) stops the fingers before the simulated WSG 50's
// finger controller reaches its force limit, so holding() stays false there.
//
// Perception-to-first-motion latency = segmentation + detection + selection
// (EpisodeResult::perception_ms).
//
// The control loops (reach, close, lift, hold) do not allocate: the
// trajectory's storage is reserved for the longest motion when the reach
// begins.

#include <functional>
#include <memory>
#include <random>
#include <string>

#include "runtime/arm/ik_solver.h"
#include "runtime/arm/safety_limits.h"
#include "runtime/hardware/arm.h"
#include "runtime/hardware/camera.h"
#include "runtime/hardware/gripper.h"
#include "runtime/pipeline/control_clock.h"
#include "runtime/pipeline/episode_result.h"
#include "runtime/pipeline/reach_generator.h"
#include "runtime/pipeline/safety_monitor.h"

namespace kg {

struct PipelineOptions {
  double control_rate_hz = 1000.0;    // reach, lift and hold loop rate
  ScenePerceptionOptions perception;  // segmentation, detection, table snapping
  GraspSelectorOptions selection;     // ranking and feasibility of grasps
  IkOptions tracking_ik = [] {        // the per-tick IK step: warm-started, no restarts
    IkOptions o;
    o.max_restarts = 0;
    o.max_iterations = 10;
    return o;
  }();
  // Reach.
  double reach_timeout = 15.0;     // s before the reach is given up (IK failure)
  double reach_tolerance = 0.002;  // m: reference and measured tool within this of the grasp centre
  double reach_angle_tolerance =
      0.03;                     // rad: and the measured orientation within this of the grasp's
  double settle_timeout = 1.0;  // s the measured tool may take to settle on a converged reference
  double push_threshold =
      0.03;  // m measured-to-reference: re-read the state (outside the final approach)
  double contact_threshold = 0.015;  // m measured-to-reference on the final approach: a collision
  double ik_error_limit = 0.01;      // m: IK residual above this for ik_error_time is an IK failure
  double ik_error_time = 0.2;        // s
  // Gripper.
  double opening_margin = 0.01;       // m added to the grasp's opening for the approach
  double grip_force = 40.0;           // N
  double close_timeout = 2.0;         // s for the fingers to stop
  double stop_window = 0.1;           // s: the fingers have stopped when the width changed
  double stop_width_change = 0.0002;  // m: by less than this over stop_window (or holding())
  double width_tolerance = 0.015;     // m: closed width vs the grasp's contact width
  double min_closed_width = 0.002;    // m: narrower means the fingers met nothing
  double slip_width = 0.003;          // m the fingers may close during the hold before it is a slip
  // Lift (its height: selection.lift) and hold.
  double lift_speed = 0.05;        // m/s mean
  double hold_time = 2.0;          // s
  int trajectory_decimation = 10;  // record every n-th control tick
  // Faults and recovery.
  int max_capture_attempts = 3;            // frames tried before "no usable frame"
  double capture_retry_wait = 1.0 / 30.0;  // s between frames (the Xtion's 30 Hz)
  double min_valid_fraction = 0.6;       // fewer returns than this fraction of the pixels: damaged
                                         // (a table-top view returns on about 90 %)
  double verify_move_threshold = 0.015;  // m the target may have moved before it is re-planned
  int max_attempts = 3;                  // grasp attempts (a missed grasp or a slip is retried)
  double retreat_height = 0.10;          // m the tool backs off upwards before a new attempt
  double open_timeout = 1.5;             // s for the fingers to open before backing off
  double command_refusal_timeout = 0.5;  // s of refused arm commands before giving up
  double command_speed_fraction = 0.9;   // joint steps limited to this fraction of the arm's speeds
  SafetyLimits safety = Lwr4Wsg50SafetyLimits();  // checked every control step

  bool IsValid(std::string* error) const;
};

// Called as each state ends (for live logs).
using StageCallback = std::function<void(const StageRecord&)>;

class GraspPipeline {
 public:
  // `library`: the models (kept by reference: it must outlive the pipeline).
  // `arm`: the arm's model (tool frame = grasp centre) and `X_WB` its base.
  // `reach`: the motion generator the reach integrates. Throws
  // kg::ArgumentError for invalid options, an empty library or a null
  // generator.
  GraspPipeline(const ModelLibrary& library, const ArmModel& arm, const Pose& X_WB,
                const Wsg50Geometry& gripper, std::unique_ptr<ReachGenerator> reach,
                PipelineOptions options = {});

  // Runs one episode from the hardware's current state. `rng` feeds the IK
  // restarts of the selection.
  EpisodeResult Run(Camera& camera, Arm& arm, Gripper& gripper, ControlClock& clock,
                    std::mt19937& rng, const StageCallback& on_stage = {});

  const PipelineOptions& options() const { return options_; }
  const ModelLibrary& library() const { return *library_; }
  const ReachGenerator& reach() const { return *reach_; }

 private:
  struct Episode;  // per-run state (grasp_pipeline.cc)
  bool Perceive(Episode& e);
  // Captures into cloud_C_ until a frame is usable (max_capture_attempts);
  // `retried` gets what was wrong with the frames before it (empty: none).
  bool CaptureFrame(Episode& e, std::string& retried);
  bool SelectTarget(Episode& e);
  // Grasp selection for detection k of e.result.perception; on success the
  // target and grasp are set. `reason` gets why not otherwise.
  bool SelectFor(Episode& e, size_t k, std::string& reason);
  bool Reach(Episode& e);
  // Re-perceives the target; sets `replanned` when it moved and a new grasp
  // was selected.
  bool Verify(Episode& e, bool& replanned);
  bool Recover(Episode& e);
  bool Close(Episode& e);
  bool Lift(Episode& e);
  bool Hold(Episode& e);
  bool GripLost(const Episode& e, double reference_width) const;

  const ModelLibrary* library_;
  ArmKinematics kinematics_;
  Pose X_WB_;
  Wsg50Geometry gripper_;
  std::unique_ptr<ReachGenerator> reach_;
  PipelineOptions options_;
  ScenePerceiver perceiver_;
  GraspSelector selector_;
  IkSolver tracker_;
  SafetyMonitor safety_;
  PointCloud cloud_C_;  // the frame buffer, reused
};

}  // namespace kg
