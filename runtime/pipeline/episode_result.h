#pragma once
// What one grasping episode did: the states it went through with their
// timings, how it ended (success, or exactly one failure cause), what was
// perceived and selected, and the tool's trajectory.

#include <optional>
#include <string>
#include <vector>

#include "runtime/pipeline/grasp_selector.h"
#include "runtime/pipeline/safety_monitor.h"
#include "runtime/pipeline/scene_perception.h"

namespace kg {

// The pipeline's states, in order. Every episode starts in kPerceive and
// ends in kSucceeded or kFailed.
enum class EpisodeState {
  kPerceive,  // capture, segment, detect
  kSelect,    // grasp selection
  kReach,     // reaching in the grasp frame, gripper opening
  kClose,     // closing the fingers
  kLift,      // straight up by the lift height
  kHold,      // holding still, watching the grip
  kVerify,    // re-perceiving the target before the final approach
  kRecover,   // after a failed grasp: fingers open, backing off, to try again
  kSucceeded,
  kFailed,
};

enum class FailureCause {
  kNone,
  kNoCluster,         // nothing on the table (or no table)
  kNoDetection,       // clusters, but no model matched any of them
  kWrongDetection,    // the fingers did not close on the object where and as wide as expected
  kNoReachableGrasp,  // every grasp hits the table or other objects, or is out of reach
  kIkFailure,         // the reach target could not be tracked within the joint limits, or timed out
  kCollisionBeforeClosing,  // the arm was stopped or deflected on the final approach
  kSlip,                    // the object was held after closing but lost while lifting or holding
  kSensorFailure,  // the camera gave no usable frame (dropped, no returns, too many missing)
  kArmRefused,     // the arm refused joint commands for longer than the pipeline waits
  kSafetyStop,     // a command would have broken a safety invariant: not sent, the arm stopped
};

// "perceive", "select", ... and "no cluster", "no detection", ... ("none" for kNone).
const char* ToString(EpisodeState state);
const char* ToString(FailureCause cause);
// All causes but kNone, in declaration order.
std::vector<FailureCause> AllFailureCauses();

// One state's visit.
struct StageRecord {
  EpisodeState state = EpisodeState::kPerceive;
  double wall_ms = 0;   // wall-clock milliseconds spent in the state
  double clock_s = 0;   // seconds of control-clock time spent (0 for perception and selection)
  std::string detail;   // one line: what happened
  bool failed = false;  // the episode failed in this state
};

// The tool at one instant of the episode (recorded at a reduced rate).
struct TrajectorySample {
  double t = 0;  // s of control-clock time since the reach began
  EpisodeState state = EpisodeState::kReach;
  Eigen::Vector3d p_WT = Eigen::Vector3d::Zero();  // measured tool origin, W, metres
  Eigen::Vector3d p_WT_ref =
      Eigen::Vector3d::Zero();  // reference the generator produced, W, metres
  double gripper_width = 0;     // m
};

struct EpisodeResult {
  bool success = false;
  FailureCause cause = FailureCause::kNone;
  std::string detail;                  // one line on how the episode ended
  std::vector<StageRecord> stages;     // in the order visited
  ScenePerception perception;          // what was seen (the frame the executed grasp came from)
  int perception_stage = -1;           // index into stages of the visit that saw `perception`
  int target = -1;                     // index into perception.detections of the object grasped
  std::optional<SelectedGrasp> grasp;  // the grasp executed
  GraspSelectionStats selection;       // of the target (or the last detection tried)
  double perception_ms = 0;            // segmentation + detection + selection, wall clock
  double perception_cpu_ms =
      0;                   // the same as CPU time of the calling thread (robust to machine load)
  double capture_ms = 0;   // Camera::Capture, wall clock (not part of perception_ms)
  bool arm_moved = false;  // any joint command was sent
  int attempts = 0;        // grasp attempts begun (perceive ... hold; retried after a miss or slip)
  int frames_retried = 0;  // camera frames not usable (dropped, no returns, too many missing)
  int target_checks = 0;   // re-perceptions of the target before the final approach
  int replans = 0;         // of those, the target had moved: the grasp was planned again
  int commands_refused = 0;  // joint commands the arm refused (each re-sent)
  SafetyReport safety;       // the invariants checked every control step
  int pushes_answered = 0;   // times the reach re-read a displaced state
  double closed_width = 0;   // m, finger opening after closing
  std::vector<TrajectorySample> trajectory;

  // The record of `state`'s first visit, or null when it was not visited.
  const StageRecord* Stage(EpisodeState state) const;
  // Control-clock seconds spent in `state` over all its visits.
  double ClockSeconds(EpisodeState state) const;
};

}  // namespace kg
