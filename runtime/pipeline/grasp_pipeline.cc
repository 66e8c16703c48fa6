#include "runtime/pipeline/grasp_pipeline.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "runtime/common/cpu_clock.h"
#include "runtime/common/error.h"

namespace kg {
namespace {

using WallClock = std::chrono::steady_clock;

double MsSince(WallClock::time_point t0) {
  return std::chrono::duration<double, std::milli>(WallClock::now() - t0).count();
}

std::string Seconds(double s) {
  std::ostringstream out;
  out.precision(2);
  out << std::fixed << s << " s";
  return out.str();
}

std::string Mm(double metres) {
  std::ostringstream s;
  s.precision(1);
  s << std::fixed << 1000.0 * metres << " mm";
  return s.str();
}

IkOptions WithMargin(IkOptions o, double margin) {
  o.limit_margin = std::max(o.limit_margin, margin);
  return o;
}

// An upper bound on the trajectory samples of one episode's motion at
// control period `dt` (s): the control ticks of the longest reach, close,
// lift (of `lift_height` metres) and hold, each with two to spare for the
// clock's rounding, one sample every trajectory_decimation ticks.
std::size_t MaxTrajectorySamples(const PipelineOptions& o, double dt, double lift_height) {
  auto ticks = [dt](double seconds) {
    return static_cast<std::size_t>(std::ceil(seconds / dt)) + 2;
  };
  const std::size_t total = ticks(o.reach_timeout) + ticks(o.close_timeout) +
                            ticks(lift_height / o.lift_speed) + ticks(o.hold_time);
  return total / static_cast<std::size_t>(o.trajectory_decimation) + 1;
}

}  // namespace

bool PipelineOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  std::string why;
  if (!(control_rate_hz > 0.0)) return fail("control_rate_hz must be positive");
  if (!perception.IsValid(&why)) return fail("perception: " + why);
  if (!selection.IsValid(&why)) return fail("selection: " + why);
  if (!tracking_ik.IsValid(&why)) return fail("tracking_ik: " + why);
  for (double v :
       {reach_timeout, reach_tolerance, reach_angle_tolerance, settle_timeout, push_threshold,
        contact_threshold, ik_error_limit, ik_error_time, grip_force, close_timeout, stop_window,
        stop_width_change, width_tolerance, min_closed_width, slip_width, lift_speed}) {
    if (!(v > 0.0)) return fail("reach, gripper and lift settings must be positive");
  }
  if (!(opening_margin >= 0.0) || !(hold_time >= 0.0)) {
    return fail("opening_margin and hold_time must not be negative");
  }
  if (trajectory_decimation < 1) return fail("trajectory_decimation must be at least 1");
  if (max_capture_attempts < 1 || max_attempts < 1)
    return fail("max_capture_attempts and max_attempts must be at least 1");
  if (!(min_valid_fraction >= 0.0 && min_valid_fraction <= 1.0))
    return fail("min_valid_fraction must be in [0, 1]");
  for (double v : {verify_move_threshold, retreat_height, open_timeout, command_refusal_timeout}) {
    if (!(v > 0.0)) return fail("fault recovery settings must be positive");
  }
  if (!(capture_retry_wait >= 0.0)) return fail("capture_retry_wait must not be negative");
  if (!(command_speed_fraction > 0.0 && command_speed_fraction <= 1.0))
    return fail("command_speed_fraction must be in (0, 1]");
  if (!safety.IsValid(&why)) return fail("safety: " + why);
  if (!(grip_force <= safety.max_grip_force)) return fail("grip_force is above the safety limit");
  return true;
}

// Everything one Run() works on.
struct GraspPipeline::Episode {
  Episode(Camera& c, Arm& a, Gripper& g, ControlClock& k, std::mt19937& r, const StageCallback& cb,
          const PipelineOptions& o, SafetyMonitor& m)
      : camera(c), arm(a), gripper(g), clock(k), rng(r), on_stage(cb), options(o), safety(m) {}
  Camera& camera;
  Arm& arm;
  Gripper& gripper;
  ControlClock& clock;
  std::mt19937& rng;
  const StageCallback& on_stage;
  const PipelineOptions& options;
  SafetyMonitor& safety;
  EpisodeResult result;
  double dt = 0.001;
  double t_motion = -1.0;  // clock time when the first reach began (< 0: not yet)
  std::int64_t ticks = 0;  // control ticks since the reach began
  JointVector q_cmd = JointVector::Zero();
  JointVector last_sent = JointVector::Zero();  // the last command the arm accepted
  double closed_width = 0.0;                    // m, where the fingers stopped on the object
  double cpu_start_ms = 0.0;                    // thread CPU time when perception began
  bool first_plan = true;  // the first perception and selection (the latency figures)
  bool retry = false;      // the failure may be retried (a missed grasp, a slip)
  EpisodeState state = EpisodeState::kPerceive;
  WallClock::time_point stage_wall;
  double stage_clock = 0.0;

  void Begin(EpisodeState s) {
    state = s;
    stage_wall = WallClock::now();
    stage_clock = clock.Now();
  }
  void End(std::string detail, bool failed = false) {
    StageRecord r{state, MsSince(stage_wall), clock.Now() - stage_clock, std::move(detail), failed};
    result.stages.push_back(r);
    if (on_stage) on_stage(result.stages.back());
  }
  bool Fail(FailureCause cause, std::string detail, bool retryable = false) {
    result.cause = cause;
    result.detail = std::string(ToString(state)) + ": " + detail;
    retry = retryable;
    End(detail, true);
    return false;
  }
  // Moves the fingers at the pipeline's grip force (checked against the
  // safety limit first).
  bool MoveGripper(double width) {
    if (!safety.CheckGripCommand(options.grip_force)) {
      return Fail(FailureCause::kSafetyStop,
                  "gripper command not sent: " + safety.last_violation());
    }
    gripper.Move(width, options.grip_force);
    return true;
  }
  // Checks q against the safety invariants, commands it (again each period
  // while the arm refuses it, up to command_refusal_timeout), lets one
  // control period pass, checks the measured state and records the
  // trajectory (while its reserved storage lasts). False when the episode
  // failed.
  bool Tick(JointVector& q, const Eigen::Vector3d& p_WT_ref, int decimation) {
    // The joint speed limiter: a step longer than command_speed_fraction of
    // the arm's speeds allows in one period is shortened (the IK's snap onto
    // a converged target, a fast stretch of the reach); the next tick's IK
    // starts from the shortened command. A step is measured from the last
    // command or from where the arm is, whichever is nearer (the SafetyMonitor's
    // rule: taking up a push's deflection moves nothing).
    const JointVector max_step = options.command_speed_fraction * dt * arm.limits().max_velocity;
    const JointVector q_measured = arm.positions();
    for (int k = 0; k < kArmDof; ++k) {
      const double from = std::abs(q[k] - last_sent[k]) <= std::abs(q[k] - q_measured[k])
                              ? last_sent[k]
                              : q_measured[k];
      q[k] = from + std::clamp(q[k] - from, -max_step[k], max_step[k]);
    }
    if (!safety.CheckCommand(q, q_measured, dt, gripper.width())) {
      return Fail(FailureCause::kSafetyStop, "command not sent: " + safety.last_violation());
    }
    double refused_for = 0.0;
    while (arm.CommandPositions(q) == CommandStatus::kRefused) {
      ++result.commands_refused;
      clock.Advance(dt);
      safety.CheckMeasured(arm.positions(), arm.velocities(), gripper.force());
      refused_for += dt;
      if (refused_for > options.command_refusal_timeout) {
        return Fail(FailureCause::kArmRefused, "the arm refused every command for " +
                                                   Seconds(refused_for) +
                                                   "; stopped, holding the last accepted command");
      }
    }
    safety.Accepted(q);
    last_sent = q;
    result.arm_moved = true;
    clock.Advance(dt);
    safety.CheckMeasured(arm.positions(), arm.velocities(), gripper.force());
    if (ticks++ % decimation == 0 && result.trajectory.size() < result.trajectory.capacity()) {
      TrajectorySample s;
      s.t = clock.Now() - t_motion;
      s.state = state;
      s.p_WT = arm.ForwardKinematics(arm.positions()).translation();
      s.p_WT_ref = p_WT_ref;
      s.gripper_width = gripper.width();
      result.trajectory.push_back(s);
    }
    return true;
  }
};

GraspPipeline::GraspPipeline(const ModelLibrary& library, const ArmModel& arm, const Pose& X_WB,
                             const Wsg50Geometry& gripper, std::unique_ptr<ReachGenerator> reach,
                             PipelineOptions options)
    : library_(&library),
      kinematics_(arm),
      X_WB_(X_WB),
      gripper_(gripper),
      reach_(std::move(reach)),
      options_(std::move(options)),
      perceiver_(library, options_.perception),
      selector_(arm, X_WB, gripper, options_.selection),
      tracker_(ArmKinematics(arm),
               WithMargin(options_.tracking_ik, options_.selection.joint_margin)),
      safety_(options_.safety, ArmKinematics(arm), X_WB, gripper) {
  std::string why;
  KG_CHECK_ARG(options_.IsValid(&why), "invalid PipelineOptions: ", why);
  KG_CHECK_ARG(reach_ != nullptr, "the reach generator is null");
}

EpisodeResult GraspPipeline::Run(Camera& camera, Arm& arm, Gripper& gripper, ControlClock& clock,
                                 std::mt19937& rng, const StageCallback& on_stage) {
  Episode e(camera, arm, gripper, clock, rng, on_stage, options_, safety_);
  e.dt = 1.0 / options_.control_rate_hz;
  e.q_cmd = arm.positions();
  e.last_sent = e.q_cmd;
  safety_.Begin(e.q_cmd);
  // Startup, not perception: the buffers for the camera's frames (a no-op after the first run).
  perceiver_.Reserve(camera.intrinsics().width * camera.intrinsics().height);
  bool ok = false;
  while (true) {
    ++e.result.attempts;
    e.retry = false;
    ok = Perceive(e) && SelectTarget(e) && Reach(e) && Close(e) && Lift(e) && Hold(e);
    if (ok || !e.retry || e.result.attempts >= options_.max_attempts || !Recover(e)) break;
  }
  e.result.success = ok;
  e.result.safety = safety_.report();
  if (ok) {
    e.result.cause = FailureCause::kNone;
    e.result.detail = "held the " + e.result.perception.detections[e.result.target].object;
    if (e.result.attempts > 1)
      e.result.detail += " (attempt " + std::to_string(e.result.attempts) + ")";
  }
  return std::move(e.result);
}

bool GraspPipeline::CaptureFrame(Episode& e, std::string& retried) {
  retried.clear();
  for (int attempt = 1;; ++attempt) {
    const auto t0 = WallClock::now();
    e.camera.Capture(cloud_C_);
    if (e.first_plan) e.result.capture_ms = MsSince(t0);
    const Eigen::Index valid = CountValid(cloud_C_);
    std::ostringstream why;
    if (cloud_C_.empty()) {
      why << "frame " << attempt << " dropped";
    } else if (valid == 0) {
      why << "frame " << attempt << " has no returns";
    } else if (valid < options_.min_valid_fraction * static_cast<double>(cloud_C_.size())) {
      why.precision(0);
      why << std::fixed << "frame " << attempt << " has "
          << 100.0 * (1.0 - static_cast<double>(valid) / static_cast<double>(cloud_C_.size()))
          << "% of its pixels missing";
    } else {
      if (!retried.empty()) retried += "; frame " + std::to_string(attempt) + " usable";
      break;
    }
    ++e.result.frames_retried;
    retried += (retried.empty() ? "" : "; ") + why.str();
    if (attempt >= options_.max_capture_attempts) {
      return e.Fail(FailureCause::kSensorFailure, retried);
    }
    e.clock.Advance(options_.capture_retry_wait);
  }
  return true;
}

bool GraspPipeline::Perceive(Episode& e) {
  e.Begin(EpisodeState::kPerceive);
  // A frame that shows nothing (no table, no cluster, no match) is taken
  // again before the episode gives up: a damaged frame can pass the
  // completeness check (half its rows lost where they showed only floor).
  std::string earlier;
  for (int frame = 1;; ++frame) {
    std::string retried;
    if (!CaptureFrame(e, retried)) return false;
    const double cpu_start_ms = ThreadCpuMs();
    ScenePerception perceived = perceiver_.Perceive(cloud_C_, e.camera.pose());
    if (e.first_plan) {
      e.cpu_start_ms = cpu_start_ms;
      e.result.perception_ms = perceived.segmentation_ms + perceived.detection_ms;
    }
    e.result.perception = std::move(perceived);
    e.result.perception_stage = static_cast<int>(e.result.stages.size());
    e.result.target = -1;
    e.result.grasp.reset();
    const ScenePerception& p = e.result.perception;
    if (p.table_status != TableTopStatus::kNoPlane) safety_.SetTable(p.table_W);
    std::ostringstream d;
    d.precision(1);
    d << std::fixed << earlier << (retried.empty() ? "" : retried + "; ") << p.valid_points
      << " points, " << ToString(p.table_status) << ", " << p.clusters.size() << " cluster(s), "
      << p.detections.size() << " detection(s), " << p.unknown_clusters.size()
      << " unknown (capture " << e.result.capture_ms << " ms, segmentation " << p.segmentation_ms
      << " ms, detection " << p.detection_ms << " ms)";
    FailureCause cause = FailureCause::kNone;
    std::string why;
    if (p.table_status == TableTopStatus::kNoPlane) {
      cause = FailureCause::kNoCluster;
      why = "no table plane";
    } else if (p.clusters.empty()) {
      cause = FailureCause::kNoCluster;
      why = "nothing on the table";
    } else if (p.detections.empty()) {
      cause = FailureCause::kNoDetection;
      why = "no model matched";
    }
    if (cause == FailureCause::kNone) {
      for (const ObjectDetection& od : p.detections) {
        d << "; " << od.object << " " << od.score << (od.turned_over ? " (turned over)" : "");
      }
      e.End(d.str());
      return true;
    }
    if (frame >= options_.max_capture_attempts) {
      return e.Fail(cause, why + " in " + std::to_string(frame) + " frame(s); " + d.str());
    }
    earlier += "frame " + std::to_string(frame) + ": " + why + "; ";
    e.clock.Advance(options_.capture_retry_wait);
  }
}

bool GraspPipeline::SelectFor(Episode& e, size_t k, std::string& reason) {
  const ScenePerception& p = e.result.perception;
  const ObjectDetection& od = p.detections[k];
  const Eigen::Matrix3Xf obstacles =
      perceiver_.ObstaclePoints(cloud_C_, e.camera.pose(), p, od.cluster);
  const GraspSelection s = selector_.Select((*library_)[od.model], od.X_WO, p.table_W,
                                            e.arm.positions(), obstacles, e.rng);
  e.result.selection = s.stats;
  if (!s.selected) {
    reason = od.object + ": " + s.reason;
    return false;
  }
  e.result.target = static_cast<int>(k);
  e.result.grasp = s.selected;
  return true;
}

namespace {

// The select stage's line: the grasp chosen and the selection's counts.
std::string SelectionLine(const ObjectDetection& od, const SelectedGrasp& g,
                          const GraspSelectionStats& st, double select_ms) {
  std::ostringstream d;
  d.precision(1);
  d << std::fixed << od.object << " grasp " << g.grasp_index << " at yaw " << g.yaw * 180.0 / M_PI
    << " deg, approach " << g.approach_angle * 180.0 / M_PI << " deg from vertical, opening "
    << Mm(g.grasp.opening) << " (" << st.ik_checks << " IK checks, " << st.rejected_table
    << " table, " << st.rejected_clutter << " clutter, " << st.rejected_ik << " unreachable; "
    << select_ms << " ms)";
  return d.str();
}

}  // namespace

bool GraspPipeline::SelectTarget(Episode& e) {
  e.Begin(EpisodeState::kSelect);
  const ScenePerception& p = e.result.perception;
  double select_ms = 0.0;
  std::string reasons;
  bool selected = false;
  for (size_t k = 0; k < p.detections.size() && !selected; ++k) {
    std::string reason;
    selected = SelectFor(e, k, reason);
    select_ms += e.result.selection.ms;
    if (!selected) reasons += (reasons.empty() ? "" : "; ") + reason;
  }
  if (e.first_plan) {
    e.result.perception_ms += select_ms;
    e.result.perception_cpu_ms = ThreadCpuMs() - e.cpu_start_ms;
    e.first_plan = false;
  }
  if (!selected) return e.Fail(FailureCause::kNoReachableGrasp, reasons);
  e.End(
      SelectionLine(p.detections[e.result.target], *e.result.grasp, e.result.selection, select_ms));
  return true;
}

bool GraspPipeline::Verify(Episode& e, bool& replanned) {
  e.Begin(EpisodeState::kVerify);
  replanned = false;
  ++e.result.target_checks;
  const ObjectDetection before = e.result.perception.detections[e.result.target];
  // The same model, nearest to where it was; a few frames when it is not seen.
  ScenePerception p;
  int found = -1;
  double moved = std::numeric_limits<double>::infinity();
  for (int frame = 0; frame < options_.max_capture_attempts && found < 0; ++frame) {
    if (frame > 0) e.clock.Advance(options_.capture_retry_wait);
    std::string retried;
    if (!CaptureFrame(e, retried)) return false;
    p = perceiver_.Perceive(cloud_C_, e.camera.pose());
    for (size_t k = 0; k < p.detections.size(); ++k) {
      const double d = (p.detections[k].X_WO.translation() - before.X_WO.translation()).norm();
      if (p.detections[k].object == before.object && d < moved) {
        moved = d;
        found = static_cast<int>(k);
      }
    }
  }
  if (found < 0) {
    return e.Fail(FailureCause::kNoDetection, "the " + before.object + " is no longer seen (" +
                                                  std::to_string(options_.max_capture_attempts) +
                                                  " frames)");
  }
  if (moved <= options_.verify_move_threshold) {
    e.End("the " + before.object + " is where it was (" + Mm(moved) + ")");
    return true;
  }
  e.result.perception = std::move(p);
  e.result.perception_stage = static_cast<int>(e.result.stages.size());
  if (e.result.perception.table_status != TableTopStatus::kNoPlane)
    safety_.SetTable(e.result.perception.table_W);
  ++e.result.replans;
  std::string reason;
  if (!SelectFor(e, static_cast<size_t>(found), reason)) {
    return e.Fail(FailureCause::kNoReachableGrasp,
                  "the " + before.object + " moved " + Mm(moved) + "; " + reason);
  }
  replanned = true;
  e.End("the " + before.object + " moved " + Mm(moved) + ": re-planned, " +
        SelectionLine(e.result.perception.detections[found], *e.result.grasp, e.result.selection,
                      e.result.selection.ms));
  return true;
}

bool GraspPipeline::Reach(Episode& e) {
  e.Begin(EpisodeState::kReach);
  const Pose X_BW = X_WB_.inverse();
  if (e.t_motion < 0.0) {
    e.t_motion = e.clock.Now();
    // The trajectory of every motion goes into storage reserved here, so
    // that no control tick (reach, close, lift, hold, recover) allocates.
    e.result.trajectory.reserve(
        2 * options_.max_attempts *
        MaxTrajectorySamples(options_, e.dt,
                             e.result.grasp->lift_height + options_.retreat_height));
  }
  const double t_begin = e.clock.Now();
  bool verified = false;
  const SelectedGrasp* g = nullptr;
  Pose X_GW, X_GT_ref;
  double ik_error_since = -1.0;
  double converged_since = -1.0;
  double t_end = 0.0;
  // (Re)starts the reach towards the current grasp from where the arm is.
  auto start = [&]() {
    g = &*e.result.grasp;
    X_GW = g->X_WG.inverse();
    // From the last command (the arm is at rest at the first start; a
    // re-plan continues the motion without a step).
    X_GT_ref = X_GW * e.arm.ForwardKinematics(e.q_cmd);
    reach_->Start((*library_)[e.result.perception.detections[e.result.target].model], X_GT_ref,
                  g->standoff);
    ik_error_since = converged_since = -1.0;
    t_end = e.clock.Now() + options_.reach_timeout;
    return e.MoveGripper(
        std::min(e.gripper.max_width(), g->grasp.opening + options_.opening_margin));
  };
  if (!start()) return false;
  while (e.clock.Now() < t_end) {
    const JointVector q = e.arm.positions();
    const Pose X_GT = X_GW * e.arm.ForwardKinematics(q);
    const double deviation = (X_GT.translation() - X_GT_ref.translation()).norm();
    const bool final_approach = X_GT_ref.translation().norm() <= g->standoff;
    if (final_approach && !verified) {
      verified = true;
      std::ostringstream d;
      d.precision(2);
      d << std::fixed << reach_->name() << " reach to the final approach, "
        << e.clock.Now() - t_begin << " s";
      e.End(d.str());
      bool replanned = false;
      if (!Verify(e, replanned)) return false;
      e.Begin(EpisodeState::kReach);
      if (replanned && !start()) return false;
      continue;
    }
    if (final_approach && deviation > options_.contact_threshold) {
      return e.Fail(FailureCause::kCollisionBeforeClosing,
                    "the tool was deflected by " + Mm(deviation) + " on the final approach, " +
                        Mm(X_GT_ref.translation().norm()) + " from the grasp");
    }
    if (!final_approach && deviation > options_.push_threshold) {
      X_GT_ref = X_GT;  // pushed: continue from where the arm is
      e.q_cmd = q;
      ++e.result.pushes_answered;
    }
    const double ref_error = X_GT_ref.translation().norm();
    const bool converged = ref_error <= options_.reach_tolerance;
    if (converged) {
      const double reach_error = X_GT.translation().norm();
      const double angle = Eigen::AngleAxisd(X_GT.linear()).angle();
      if (reach_error <= options_.reach_tolerance && angle <= options_.reach_angle_tolerance) {
        std::ostringstream d;
        d.precision(2);
        d << std::fixed << reach_->name() << " reach, " << e.clock.Now() - t_begin << " s, ended "
          << Mm(reach_error) << " and " << angle * 180.0 / M_PI << " deg from the grasp"
          << (e.result.pushes_answered
                  ? ", " + std::to_string(e.result.pushes_answered) + " push(es) answered"
                  : "");
        e.End(d.str());
        return true;
      }
      if (converged_since < 0.0) converged_since = e.clock.Now();
      if (e.clock.Now() - converged_since > options_.settle_timeout) {
        return e.Fail(FailureCause::kCollisionBeforeClosing,
                      "the tool stopped " + Mm(reach_error) + " short of the grasp");
      }
    } else {
      converged_since = -1.0;
    }
    const Pose X_GT_next = converged ? Pose::Identity() : reach_->Next(X_GT_ref, e.dt);
    const Pose X_WT_target = g->X_WG * X_GT_next;
    const IkResult ik = tracker_.Solve(X_BW * X_WT_target, e.q_cmd, e.rng);
    e.q_cmd = ik.q;
    if (ik.position_error > options_.ik_error_limit) {
      if (ik_error_since < 0.0) ik_error_since = e.clock.Now();
      if (e.clock.Now() - ik_error_since > options_.ik_error_time) {
        return e.Fail(FailureCause::kIkFailure,
                      "IK cannot track the reach target within the joint limits (" +
                          Mm(ik.position_error) + " off)");
      }
    } else {
      ik_error_since = -1.0;
    }
    X_GT_ref = X_GT_next;
    if (!e.Tick(e.q_cmd, X_WT_target.translation(), options_.trajectory_decimation)) return false;
  }
  return e.Fail(FailureCause::kIkFailure,
                "the reach did not converge within " + Seconds(options_.reach_timeout));
}

bool GraspPipeline::Close(Episode& e) {
  e.Begin(EpisodeState::kClose);
  const SelectedGrasp& g = *e.result.grasp;
  if (!e.MoveGripper(0.0)) return false;
  const Eigen::Vector3d p_ref = g.X_WG.translation();
  const double t0 = e.clock.Now();
  // The fingers have stopped when the width changed by less than
  // stop_width_change over stop_window (or the gripper reports holding).
  double window_start = t0, window_width = e.gripper.width();
  bool stopped = false;
  while (e.clock.Now() - t0 < options_.close_timeout &&
         e.gripper.width() > options_.min_closed_width) {
    if (!e.Tick(e.q_cmd, p_ref, options_.trajectory_decimation)) return false;
    if (e.clock.Now() - window_start >= options_.stop_window) {
      stopped = e.gripper.holding() ||
                std::abs(e.gripper.width() - window_width) < options_.stop_width_change;
      if (stopped) break;
      window_start = e.clock.Now();
      window_width = e.gripper.width();
    }
  }
  const double width = e.gripper.width();
  e.result.closed_width = width;
  e.closed_width = width;
  if (width <= options_.min_closed_width) {
    return e.Fail(FailureCause::kWrongDetection,
                  "the fingers closed on nothing: the object is not where it was detected", true);
  }
  if (!stopped) {
    return e.Fail(
        FailureCause::kWrongDetection,
        "the fingers did not stop on the object within " + Seconds(options_.close_timeout), true);
  }
  if (std::abs(width - g.grasp.width) > options_.width_tolerance) {
    return e.Fail(
        FailureCause::kWrongDetection,
        "the fingers stopped at " + Mm(width) + ", the grasp expects " + Mm(g.grasp.width), true);
  }
  e.End("fingers stopped at " + Mm(width) + " (grasp width " + Mm(g.grasp.width) + ")" +
        (e.gripper.holding() ? ", holding at the force limit" : ""));
  return true;
}

// The grip is lost when the fingers close further than slip_width below
// `reference_width` (the object slides out from between them) or meet.
bool GraspPipeline::GripLost(const Episode& e, double reference_width) const {
  const double width = e.gripper.width();
  return width < reference_width - options_.slip_width || width <= options_.min_closed_width;
}

bool GraspPipeline::Lift(Episode& e) {
  e.Begin(EpisodeState::kLift);
  const Pose X_BW = X_WB_.inverse();
  const Pose X_WT0 = e.arm.ForwardKinematics(e.q_cmd);
  const double height = e.result.grasp->lift_height;
  const double duration = height / options_.lift_speed;
  const double t0 = e.clock.Now();
  while (true) {
    const double s = std::min(1.0, (e.clock.Now() - t0) / duration);
    const double h = height * (0.5 - 0.5 * std::cos(M_PI * s));
    const Pose X_WT = Translation(h * Eigen::Vector3d::UnitZ()) * X_WT0;
    const IkResult ik = tracker_.Solve(X_BW * X_WT, e.q_cmd, e.rng);
    if (ik.position_error > options_.ik_error_limit) {
      return e.Fail(FailureCause::kIkFailure,
                    "IK cannot track the lift (" + Mm(ik.position_error) + " off)");
    }
    e.q_cmd = ik.q;
    if (!e.Tick(e.q_cmd, X_WT.translation(), options_.trajectory_decimation)) return false;
    if (e.gripper.width() <= options_.min_closed_width) {
      return e.Fail(FailureCause::kSlip, "dropped the object " + Mm(h) + " up (the fingers met)",
                    true);
    }
    if (s >= 1.0) break;
  }
  const double turned = e.closed_width - e.gripper.width();
  e.End("lifted " + Mm(height) + ", fingers at " + Mm(e.gripper.width()) +
        (turned > options_.slip_width
             ? " (" + Mm(turned) + " narrower: the object turned in the fingers)"
             : ""));
  return true;
}

bool GraspPipeline::Hold(Episode& e) {
  e.Begin(EpisodeState::kHold);
  const Eigen::Vector3d p_ref = e.arm.ForwardKinematics(e.q_cmd).translation();
  const double width0 = e.gripper.width();
  const double t0 = e.clock.Now();
  while (e.clock.Now() - t0 < options_.hold_time) {
    if (!e.Tick(e.q_cmd, p_ref, options_.trajectory_decimation)) return false;
    if (GripLost(e, width0)) {
      return e.Fail(FailureCause::kSlip,
                    "lost the grip after " + Seconds(e.clock.Now() - t0) + " (fingers at " +
                        Mm(e.gripper.width()) + ")",
                    true);
    }
  }
  e.End("held for " + Seconds(options_.hold_time) + ", fingers at " + Mm(e.gripper.width()));
  return true;
}

bool GraspPipeline::Recover(Episode& e) {
  e.Begin(EpisodeState::kRecover);
  const Pose X_BW = X_WB_.inverse();
  if (!e.MoveGripper(e.gripper.max_width())) return false;
  // The fingers open first (they may be around the object), then the tool
  // backs off straight up.
  const double t_open = e.clock.Now();
  const Eigen::Vector3d p_hold = e.arm.ForwardKinematics(e.q_cmd).translation();
  while (e.gripper.width() < e.gripper.max_width() - options_.stop_width_change &&
         e.clock.Now() - t_open < options_.open_timeout) {
    if (!e.Tick(e.q_cmd, p_hold, options_.trajectory_decimation)) return false;
  }
  const Pose X_WT0 = e.arm.ForwardKinematics(e.q_cmd);
  const double duration = options_.retreat_height / options_.lift_speed;
  const double t0 = e.clock.Now();
  double h = 0.0;
  for (double s = 0.0; s < 1.0;) {
    s = std::min(1.0, (e.clock.Now() - t0) / duration);
    h = options_.retreat_height * (0.5 - 0.5 * std::cos(M_PI * s));
    const Pose X_WT = Translation(h * Eigen::Vector3d::UnitZ()) * X_WT0;
    const IkResult ik = tracker_.Solve(X_BW * X_WT, e.q_cmd, e.rng);
    if (ik.position_error > options_.ik_error_limit) {
      return e.Fail(FailureCause::kIkFailure,
                    "IK cannot track the retreat (" + Mm(ik.position_error) + " off)");
    }
    e.q_cmd = ik.q;
    if (!e.Tick(e.q_cmd, X_WT.translation(), options_.trajectory_decimation)) return false;
  }
  e.End("fingers open at " + Mm(e.gripper.width()) + ", backed off " + Mm(h) +
        " upwards; attempt " + std::to_string(e.result.attempts + 1) + " of " +
        std::to_string(options_.max_attempts));
  return true;
}

}  // namespace kg
