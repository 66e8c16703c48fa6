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
  return true;
}

// Everything one Run() works on.
struct GraspPipeline::Episode {
  Episode(Camera& c, Arm& a, Gripper& g, ControlClock& k, std::mt19937& r, const StageCallback& cb)
      : camera(c), arm(a), gripper(g), clock(k), rng(r), on_stage(cb) {}
  Camera& camera;
  Arm& arm;
  Gripper& gripper;
  ControlClock& clock;
  std::mt19937& rng;
  const StageCallback& on_stage;
  EpisodeResult result;
  double dt = 0.001;
  double t_motion = 0.0;   // clock time when the reach began
  std::int64_t ticks = 0;  // control ticks since the reach began
  JointVector q_cmd = JointVector::Zero();
  double closed_width = 0.0;  // m, where the fingers stopped on the object
  double cpu_start_ms = 0.0;  // thread CPU time when perception began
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
  bool Fail(FailureCause cause, std::string detail) {
    result.cause = cause;
    result.detail = std::string(ToString(state)) + ": " + detail;
    End(detail, true);
    return false;
  }
  // Commands q, lets one control period pass and records the trajectory.
  void Tick(const JointVector& q, const Eigen::Vector3d& p_WT_ref, int decimation) {
    arm.CommandPositions(q);
    result.arm_moved = true;
    clock.Advance(dt);
    if (ticks++ % decimation == 0) {
      TrajectorySample s;
      s.t = clock.Now() - t_motion;
      s.state = state;
      s.p_WT = arm.ForwardKinematics(arm.positions()).translation();
      s.p_WT_ref = p_WT_ref;
      s.gripper_width = gripper.width();
      result.trajectory.push_back(s);
    }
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
               WithMargin(options_.tracking_ik, options_.selection.joint_margin)) {
  std::string why;
  KG_CHECK_ARG(options_.IsValid(&why), "invalid PipelineOptions: ", why);
  KG_CHECK_ARG(reach_ != nullptr, "the reach generator is null");
}

EpisodeResult GraspPipeline::Run(Camera& camera, Arm& arm, Gripper& gripper, ControlClock& clock,
                                 std::mt19937& rng, const StageCallback& on_stage) {
  Episode e(camera, arm, gripper, clock, rng, on_stage);
  e.dt = 1.0 / options_.control_rate_hz;
  e.q_cmd = arm.positions();
  // Startup, not perception: the buffers for the camera's frames (a no-op after the first run).
  perceiver_.Reserve(camera.intrinsics().width * camera.intrinsics().height);
  const bool ok = Perceive(e) && SelectTarget(e) && Reach(e) && Close(e) && Lift(e) && Hold(e);
  e.result.success = ok;
  if (ok) e.result.detail = "held the " + e.result.perception.detections[e.result.target].object;
  return std::move(e.result);
}

bool GraspPipeline::Perceive(Episode& e) {
  e.Begin(EpisodeState::kPerceive);
  const auto t0 = WallClock::now();
  e.camera.Capture(cloud_C_);
  e.result.capture_ms = MsSince(t0);
  e.cpu_start_ms = ThreadCpuMs();
  e.result.perception = perceiver_.Perceive(cloud_C_, e.camera.pose());
  const ScenePerception& p = e.result.perception;
  e.result.perception_ms = p.segmentation_ms + p.detection_ms;
  std::ostringstream d;
  d.precision(1);
  d << std::fixed << p.valid_points << " points, " << ToString(p.table_status) << ", "
    << p.clusters.size() << " cluster(s), " << p.detections.size() << " detection(s), "
    << p.unknown_clusters.size() << " unknown (capture " << e.result.capture_ms
    << " ms, segmentation " << p.segmentation_ms << " ms, detection " << p.detection_ms << " ms)";
  if (p.table_status == TableTopStatus::kNoPlane)
    return e.Fail(FailureCause::kNoCluster, "no table plane; " + d.str());
  if (p.clusters.empty())
    return e.Fail(FailureCause::kNoCluster, "nothing on the table; " + d.str());
  if (p.detections.empty())
    return e.Fail(FailureCause::kNoDetection, "no model matched; " + d.str());
  for (const ObjectDetection& od : p.detections) {
    d << "; " << od.object << " " << od.score << (od.turned_over ? " (turned over)" : "");
  }
  e.End(d.str());
  return true;
}

bool GraspPipeline::SelectTarget(Episode& e) {
  e.Begin(EpisodeState::kSelect);
  const ScenePerception& p = e.result.perception;
  const JointVector q_now = e.arm.positions();
  double select_ms = 0.0;
  std::string reasons;
  for (size_t k = 0; k < p.detections.size(); ++k) {
    const ObjectDetection& od = p.detections[k];
    const Eigen::Matrix3Xf obstacles =
        perceiver_.ObstaclePoints(cloud_C_, e.camera.pose(), p, od.cluster);
    const GraspSelection s =
        selector_.Select((*library_)[od.model], od.X_WO, p.table_W, q_now, obstacles, e.rng);
    select_ms += s.stats.ms;
    e.result.selection = s.stats;
    if (s.selected) {
      e.result.target = static_cast<int>(k);
      e.result.grasp = s.selected;
      e.result.perception_ms += select_ms;
      e.result.perception_cpu_ms = ThreadCpuMs() - e.cpu_start_ms;
      std::ostringstream d;
      d.precision(1);
      d << std::fixed << od.object << " grasp " << s.selected->grasp_index << " at yaw "
        << s.selected->yaw * 180.0 / M_PI << " deg, approach "
        << s.selected->approach_angle * 180.0 / M_PI << " deg from vertical, opening "
        << Mm(s.selected->grasp.opening) << " (" << s.stats.ik_checks << " IK checks, "
        << s.stats.rejected_table << " table, " << s.stats.rejected_clutter << " clutter, "
        << s.stats.rejected_ik << " unreachable; " << select_ms << " ms)";
      e.End(d.str());
      return true;
    }
    reasons += (reasons.empty() ? "" : "; ") + od.object + ": " + s.reason;
  }
  e.result.perception_ms += select_ms;
  e.result.perception_cpu_ms = ThreadCpuMs() - e.cpu_start_ms;
  return e.Fail(FailureCause::kNoReachableGrasp, reasons);
}

bool GraspPipeline::Reach(Episode& e) {
  e.Begin(EpisodeState::kReach);
  const SelectedGrasp& g = *e.result.grasp;
  const Pose X_BW = X_WB_.inverse();
  const Pose X_GW = g.X_WG.inverse();
  e.t_motion = e.clock.Now();
  // The trajectory of the whole motion goes into storage reserved here, so
  // that no control tick (reach, close, lift, hold) allocates.
  e.result.trajectory.reserve(MaxTrajectorySamples(options_, e.dt, g.lift_height));
  e.gripper.Move(std::min(e.gripper.max_width(), g.grasp.opening + options_.opening_margin),
                 options_.grip_force);
  Pose X_GT_ref = X_GW * e.arm.ForwardKinematics(e.arm.positions());
  reach_->Start((*library_)[e.result.perception.detections[e.result.target].model], X_GT_ref,
                g.standoff);
  double ik_error_since = -1.0;
  double converged_since = -1.0;
  const double t_end = e.t_motion + options_.reach_timeout;
  while (e.clock.Now() < t_end) {
    const JointVector q = e.arm.positions();
    const Pose X_GT = X_GW * e.arm.ForwardKinematics(q);
    const double deviation = (X_GT.translation() - X_GT_ref.translation()).norm();
    const bool final_approach = X_GT_ref.translation().norm() <= g.standoff;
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
        d << std::fixed << reach_->name() << " reach, " << e.clock.Now() - e.t_motion
          << " s, ended " << Mm(reach_error) << " and " << angle * 180.0 / M_PI
          << " deg from the grasp"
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
    const Pose X_WT_target = g.X_WG * X_GT_next;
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
    e.Tick(e.q_cmd, X_WT_target.translation(), options_.trajectory_decimation);
  }
  return e.Fail(FailureCause::kIkFailure,
                "the reach did not converge within " + Seconds(options_.reach_timeout));
}

bool GraspPipeline::Close(Episode& e) {
  e.Begin(EpisodeState::kClose);
  const SelectedGrasp& g = *e.result.grasp;
  e.gripper.Move(0.0, options_.grip_force);
  const Eigen::Vector3d p_ref = g.X_WG.translation();
  const double t0 = e.clock.Now();
  // The fingers have stopped when the width changed by less than
  // stop_width_change over stop_window (or the gripper reports holding).
  double window_start = t0, window_width = e.gripper.width();
  bool stopped = false;
  while (e.clock.Now() - t0 < options_.close_timeout &&
         e.gripper.width() > options_.min_closed_width) {
    e.Tick(e.q_cmd, p_ref, options_.trajectory_decimation);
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
                  "the fingers closed on nothing: the object is not where it was detected");
  }
  if (!stopped) {
    return e.Fail(FailureCause::kWrongDetection, "the fingers did not stop on the object within " +
                                                     Seconds(options_.close_timeout));
  }
  if (std::abs(width - g.grasp.width) > options_.width_tolerance) {
    return e.Fail(FailureCause::kWrongDetection, "the fingers stopped at " + Mm(width) +
                                                     ", the grasp expects " + Mm(g.grasp.width));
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
    e.Tick(e.q_cmd, X_WT.translation(), options_.trajectory_decimation);
    if (e.gripper.width() <= options_.min_closed_width) {
      return e.Fail(FailureCause::kSlip, "dropped the object " + Mm(h) + " up (the fingers met)");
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
    e.Tick(e.q_cmd, p_ref, options_.trajectory_decimation);
    if (GripLost(e, width0)) {
      return e.Fail(FailureCause::kSlip, "lost the grip after " + Seconds(e.clock.Now() - t0) +
                                             " (fingers at " + Mm(e.gripper.width()) + ")");
    }
  }
  e.End("held for " + Seconds(options_.hold_time) + ", fingers at " + Mm(e.gripper.width()));
  return true;
}

}  // namespace kg
