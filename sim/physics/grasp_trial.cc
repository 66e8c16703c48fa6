#include "sim/physics/grasp_trial.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include "runtime/arm/kuka_lwr4.h"
#include "runtime/common/error.h"

namespace kg {
namespace {

// Joint waypoints for a straight tool path X_BT0 -> X_BT1 (translation
// linear, rotation slerped), each solved from the previous one without
// restarts so the arm stays on one IK branch. False (and `why`) on a failed
// solve or a jump larger than max_jump.
bool PlanLine(const IkSolver& tracker, const Pose& X_BT0, const Pose& X_BT1,
              const JointVector& q_start, const GraspTrialOptions& opt, std::mt19937& rng,
              std::vector<JointVector>& path, std::string& why) {
  const double length = (X_BT1.translation() - X_BT0.translation()).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(length / opt.waypoint_spacing)));
  const Eigen::Quaterniond r0(X_BT0.linear()), r1(X_BT1.linear());
  path.assign(1, q_start);
  for (int s = 1; s <= n; ++s) {
    const double t = static_cast<double>(s) / n;
    const Pose X = MakePose(r0.slerp(t, r1).toRotationMatrix(),
                            (1.0 - t) * X_BT0.translation() + t * X_BT1.translation());
    const IkResult r = tracker.Solve(X, path.back(), rng);
    if (!r.success()) {
      std::ostringstream msg;
      msg << "no IK at " << t * length << " m of " << length << " m (" << ToString(r.status) << ")";
      why = msg.str();
      return false;
    }
    if ((r.q - path.back()).cwiseAbs().maxCoeff() > opt.max_joint_jump) {
      std::ostringstream msg;
      msg << "IK jumps " << (r.q - path.back()).cwiseAbs().maxCoeff() << " rad at " << t * length
          << " m";
      why = msg.str();
      return false;
    }
    path.push_back(r.q);
  }
  return true;
}

// Steps the world and notes whether the robot touched the table.
struct Monitor {
  bool table_contact = false;
  void Step(SimWorld& world) {
    world.Step();
    table_contact = table_contact || world.RobotTableContacts() > 0;
  }
  void StepFor(SimWorld& world, double seconds) {
    const double t_end = world.time() + seconds - 0.5 * world.options().timestep;
    while (world.time() < t_end) Step(world);
  }
};

// Commands the path's waypoints one after the other, `segment_time` seconds
// each, interpolating linearly at every physics step.
void FollowPath(SimWorld& world, const std::vector<JointVector>& path, double segment_time,
                Monitor& monitor) {
  const double dt = world.options().timestep;
  const int n = std::max(1, static_cast<int>(std::ceil(segment_time / dt)));
  for (size_t k = 1; k < path.size(); ++k) {
    for (int s = 1; s <= n; ++s) {
      const double t = static_cast<double>(s) / n;
      world.arm().CommandPositions((1.0 - t) * path[k - 1] + t * path[k]);
      monitor.Step(world);
    }
  }
}

// Joint-space move with a cosine velocity profile, no joint above
// `fraction` of its velocity limit on average.
void MoveJoints(SimWorld& world, const JointVector& q0, const JointVector& q1, double fraction,
                Monitor& monitor) {
  const JointVector& vmax = world.arm().limits().max_velocity;
  const double duration =
      std::max(0.2, ((q1 - q0).cwiseAbs().cwiseQuotient(fraction * vmax)).maxCoeff());
  const double dt = world.options().timestep;
  const int n = static_cast<int>(std::ceil(duration / dt));
  for (int s = 1; s <= n; ++s) {
    const double t = 0.5 - 0.5 * std::cos(M_PI * s / n);
    world.arm().CommandPositions((1.0 - t) * q0 + t * q1);
    monitor.Step(world);
  }
}

}  // namespace

bool GraspTrialOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  std::string why;
  if (!lift.IsValid(&why)) return fail(why);
  if (!(min_standoff >= 0.0)) return fail("min_standoff must not be negative");
  if (!positive(approach_speed)) return fail("approach_speed must be positive");
  if (!positive(joint_speed_fraction) || joint_speed_fraction > 1.0)
    return fail("joint_speed_fraction must be in (0, 1]");
  if (!positive(grip_force)) return fail("grip_force must be positive");
  if (!(opening_margin >= 0.0)) return fail("opening_margin must not be negative");
  if (!positive(close_timeout) || !(settle_time >= 0.0) || !(hold_time >= 0.0))
    return fail("close_timeout must be positive, settle_time and hold_time not negative");
  if (!positive(waypoint_spacing) || !positive(max_joint_jump))
    return fail("waypoint_spacing and max_joint_jump must be positive");
  if (!positive(lifted_fraction) || lifted_fraction > 1.0)
    return fail("lifted_fraction must be in (0, 1]");
  if (yaw_samples < 1) return fail("yaw_samples must be at least 1");
  if (!ik.IsValid(&why)) return fail("ik: " + why);
  return true;
}

const char* ToString(GraspOutcome outcome) {
  switch (outcome) {
    case GraspOutcome::kLifted:
      return "lifted";
    case GraspOutcome::kTilted:
      return "tilted";
    case GraspOutcome::kNotLifted:
      return "not lifted";
    case GraspOutcome::kUnreachable:
      return "unreachable";
  }
  return "unknown";
}

// Points along each pad face (tip to the pad's proximal end) at which the
// object's slip relative to the gripper is measured.
constexpr int kPadPoints = 5;

GraspTrialResult RunGraspTrial(SimWorld& world, int object, const Grasp& grasp,
                               const GraspTrialOptions& opt, std::mt19937& rng) {
  std::string why;
  KG_CHECK_ARG(opt.IsValid(&why), "invalid GraspTrialOptions: ", why);
  KG_CHECK_ARG(object >= 0 && object < world.num_objects(), "object index ", object,
               " out of range [0, ", world.num_objects(), ")");
  const double stroke = world.gripper().max_width();
  KG_CHECK_ARG(grasp.opening > 0.0 && grasp.opening <= stroke + 1e-9, "grasp opening ",
               grasp.opening, " m outside (0, ", stroke, "]");
  KG_CHECK_ARG(opt.grip_force <= world.options().gripper.max_force, "grip_force ", opt.grip_force,
               " N above the gripper's ", world.options().gripper.max_force, " N");
  const auto wall_start = std::chrono::steady_clock::now();
  const double t_start = world.time();
  const std::int64_t steps_start = world.steps();
  GraspTrialResult result;
  auto finish = [&](GraspOutcome outcome, std::string reason) {
    result.outcome = outcome;
    result.reason = std::move(reason);
    result.sim_time = world.time() - t_start;
    result.steps = world.steps() - steps_start;
    result.wall_time =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    return result;
  };

  SimArm& arm = world.arm();
  SimGripper& gripper = world.gripper();
  world.StepFor(opt.settle_time);

  // Plan everything before moving: pre-grasp, approach, lift. The yaw of a
  // grasp of an object symmetric about z_O is free (detection cannot tell
  // it): the stored one first, then turned by increasing angles, until one
  // is reachable.
  const Pose X_BW = arm.base_pose().inverse();
  const Pose X_WO = world.ObjectPose(object);
  const Scene& scene = world.scene();
  const int yaws = scene.objects[object].symmetry == Symmetry::kContinuousZ ? opt.yaw_samples : 1;
  const IkSolver ik(arm.kinematics(), opt.ik);
  IkOptions tracking = opt.ik;
  tracking.max_restarts = 0;
  const IkSolver tracker(arm.kinematics(), tracking);
  const double standoff = std::max(grasp.standoff, opt.min_standoff);
  Pose X_WG, X_WL;
  IkResult pre;
  std::vector<JointVector> approach, lift;
  std::string unreachable;
  for (int k = 0; k < yaws; ++k) {
    // 0, +1, -1, +2, -2, ... steps of a full turn / yaws.
    const int step = (k + 1) / 2 * (k % 2 == 1 ? 1 : -1);
    result.yaw = 2.0 * M_PI * step / yaws;
    const Pose X_OG =
        MakePose(AxisAngle(Eigen::Vector3d::UnitZ(), result.yaw), Eigen::Vector3d::Zero()) *
        grasp.X_OG;
    X_WG = X_WO * X_OG;
    const Pose X_WP = X_WG * Translation(Eigen::Vector3d(0.0, 0.0, -standoff));
    result.lift_height =
        LiftHeight(opt.lift, SwingRadius(scene.objects[object].geometry, X_OG.translation()),
                   X_WG.translation().z() - scene.table.height);
    X_WL = Translation(Eigen::Vector3d(0.0, 0.0, result.lift_height)) * X_WG;
    pre = ik.Solve(X_BW * X_WP, arm.positions(), rng);
    if (!pre.success()) {
      unreachable = std::string("pre-grasp: ") + ToString(pre.status);
    } else if (!PlanLine(tracker, X_BW * X_WP, X_BW * X_WG, pre.q, opt, rng, approach, why)) {
      unreachable = "approach: " + why;
    } else if (!PlanLine(tracker, X_BW * X_WG, X_BW * X_WL, approach.back(), opt, rng, lift, why)) {
      unreachable = "lift: " + why;
    } else {
      unreachable.clear();
      break;
    }
  }
  if (!unreachable.empty()) {
    if (yaws > 1) unreachable += " (at each of " + std::to_string(yaws) + " yaws)";
    return finish(GraspOutcome::kUnreachable, unreachable);
  }

  // Execute.
  Monitor monitor;
  const double segment_time = opt.waypoint_spacing / opt.approach_speed;
  gripper.Move(std::min(stroke, grasp.opening + opt.opening_margin), opt.grip_force);
  MoveJoints(world, arm.commanded(), pre.q, opt.joint_speed_fraction, monitor);
  monitor.StepFor(world, opt.settle_time);
  const Eigen::Vector3d p_before = world.ObjectPose(object).translation();
  FollowPath(world, approach, segment_time, monitor);
  gripper.Move(0.0, opt.grip_force);
  const double t_close = world.time();
  monitor.StepFor(world, 0.05);
  while (world.time() - t_close < opt.close_timeout && !gripper.holding() &&
         gripper.width() > 0.001) {
    monitor.Step(world);
  }
  monitor.StepFor(world, opt.settle_time);
  result.width_closed = gripper.width();
  const Pose X_WO_closed = world.ObjectPose(object);
  const Eigen::Vector3d p_closed = X_WO_closed.translation();
  result.object_shift = (p_closed - p_before).norm();
  const Eigen::Vector3d p_OG =
      X_WO_closed.inverse() * X_WG.translation();                   // grasp centre on the object
  const Pose X_WT_closed = arm.ForwardKinematics(arm.positions());  // measured tool frame
  const double tool_z0 = X_WT_closed.translation().z();
  // The object's material points on the pad faces at closing (object frame):
  // the pinch holds the object at some of them, wherever along the pads.
  const Wsg50Geometry& wsg = world.options().gripper;
  std::vector<Eigen::Vector3d> pad_points_T, pad_points_O;
  for (const Finger f : {Finger::kA, Finger::kB}) {
    for (int k = 0; k < kPadPoints; ++k) {
      const double z = wsg.tip_z() - wsg.pad_length * k / (kPadPoints - 1);
      pad_points_T.emplace_back(Wsg50Geometry::PadFaceX(f, result.width_closed), 0.0, z);
      pad_points_O.push_back(X_WO_closed.inverse() * (X_WT_closed * pad_points_T.back()));
    }
  }
  FollowPath(world, lift, segment_time, monitor);
  monitor.StepFor(world, opt.hold_time);
  result.table_contact = monitor.table_contact;

  const Pose X_WO_end = world.ObjectPose(object);
  result.object_rise = (X_WO_end * p_OG).z() - (X_WO_closed * p_OG).z();
  result.origin_rise = X_WO_end.translation().z() - p_closed.z();
  result.tilt = RotationAngle(X_WO_closed.linear(), X_WO_end.linear());
  const Pose X_WT_end = arm.ForwardKinematics(arm.positions());
  result.gripper_rise = X_WT_end.translation().z() - tool_z0;
  result.pinch_slip = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < pad_points_T.size(); ++k) {
    const Eigen::Vector3d p_T_end = X_WT_end.inverse() * (X_WO_end * pad_points_O[k]);
    result.pinch_slip = std::min(result.pinch_slip, (p_T_end - pad_points_T[k]).norm());
  }
  result.width_final = gripper.width();
  result.holding = gripper.holding();
  result.finger_contacts = world.FingerContacts(object);
  result.object_on_table = world.ObjectTableContacts(object) > 0;
  std::ostringstream msg;
  msg.precision(3);
  msg << std::fixed << "object rose " << result.object_rise << " m at the grasp with the gripper's "
      << result.gripper_rise << " m (tilt " << result.tilt * 180.0 / M_PI << " deg); fingers at "
      << 1000.0 * result.width_final << " mm, " << result.finger_contacts
      << " finger contacts, slip at the pads " << result.pinch_slip << " m";
  // Judged by what the object did relative to the gripper: the gripper came
  // up and the object stayed in the pinch, however it turned about it (a
  // tilted pinch turns the object about its contacts, which lowers the
  // point at the grasp centre without any slip).
  const double allowed_slip = (1.0 - opt.lifted_fraction) * result.lift_height;
  const bool lifted = result.gripper_rise >= opt.lifted_fraction * result.lift_height &&
                      result.pinch_slip <= allowed_slip && result.finger_contacts > 0;
  if (!lifted && result.width_closed <= 0.001) msg << "; the fingers closed on nothing";
  if (result.table_contact) msg << "; the robot touched the table";
  if (result.object_on_table) msg << "; the object still touches the table";
  const GraspOutcome outcome =
      !lifted ? GraspOutcome::kNotLifted
              : (result.object_on_table ? GraspOutcome::kTilted : GraspOutcome::kLifted);
  return finish(outcome, msg.str());
}

int GraspTrials::count(GraspOutcome outcome) const {
  return static_cast<int>(
      std::count_if(results.begin(), results.end(),
                    [&](const GraspTrialResult& r) { return r.outcome == outcome; }));
}

GraspTrials RunGraspTrials(const Scene& scene, int object, const GraspSet& grasps, int first,
                           int last, const SimWorldOptions& world_options,
                           const GraspTrialOptions& options, std::mt19937& rng,
                           const GraspTrialsProgress& progress) {
  KG_CHECK_ARG(first >= 0 && first <= last && last < static_cast<int>(grasps.size()),
               "grasp range [", first, ", ", last, "] outside the set's [0, ", grasps.size(), ")");
  const ArmModel arm = KukaLwr4(world_options.gripper.X_GF().inverse());
  GraspTrials trials;
  trials.first = first;
  trials.last = last;
  for (int k = first; k <= last; ++k) {
    SimWorld world(scene, arm, world_options);
    trials.results.push_back(RunGraspTrial(world, object, grasps[k], options, rng));
    if (progress) progress(trials);
  }
  return trials;
}

}  // namespace kg
