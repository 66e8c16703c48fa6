#include "runtime/pipeline/grasp_selector.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "runtime/common/error.h"

namespace kg {
namespace {

constexpr double kPathStep = 0.02;     // m between IK waypoints along the approach and the lift
constexpr double kMaxJointJump = 0.3;  // rad between neighbouring waypoints (more: a branch change)

ArmModel ShrunkLimits(ArmModel arm, double margin) {
  arm.limits.lower.array() += margin;
  arm.limits.upper.array() -= margin;
  arm.home = arm.home.cwiseMax(arm.limits.lower).cwiseMin(arm.limits.upper);
  return arm;
}

IkOptions WithoutRestarts(IkOptions o) {
  o.max_restarts = 0;
  return o;
}

struct Candidate {
  int grasp = -1;
  double yaw = 0.0;
  Pose X_WG;
  double approach_angle = 0.0;
  int bin = 0;
  double score = 0.0;
  double wrist_turn = 0.0;
};

// Joint waypoints along the straight tool path X_BT0 -> X_BT1 (B frame) from
// q0, each seeded by the previous; false on a failed solve or a jump.
bool TrackLine(const IkSolver& tracker, const Pose& X_BT0, const Pose& X_BT1, const JointVector& q0,
               std::mt19937& rng, JointVector* q_end) {
  const double length = (X_BT1.translation() - X_BT0.translation()).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(length / kPathStep)));
  const Eigen::Quaterniond r0(X_BT0.linear()), r1(X_BT1.linear());
  JointVector q = q0;
  for (int s = 1; s <= n; ++s) {
    const double t = static_cast<double>(s) / n;
    const Pose X = MakePose(r0.slerp(t, r1).toRotationMatrix(),
                            (1.0 - t) * X_BT0.translation() + t * X_BT1.translation());
    const IkResult r = tracker.Solve(X, q, rng);
    if (!r.success() || (r.q - q).cwiseAbs().maxCoeff() > kMaxJointJump) return false;
    q = r.q;
  }
  *q_end = q;
  return true;
}

}  // namespace

bool GraspSelectorOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  if (yaw_samples < 1) return fail("yaw_samples must be at least 1");
  if (!(approach_bin_rad > 0.0)) return fail("approach_bin_rad must be positive");
  if (!(min_standoff >= 0.0)) return fail("min_standoff must not be negative");
  if (!lift.IsValid(error)) return false;
  if (!(table_clearance >= 0.0) || !(clutter_margin >= 0.0))
    return fail("clearances must not be negative");
  if (!(joint_margin >= 0.0)) return fail("joint_margin must not be negative");
  if (max_ik_candidates < 1) return fail("max_ik_candidates must be at least 1");
  std::string why;
  if (!ik.IsValid(&why)) return fail("ik: " + why);
  return true;
}

GraspSelector::GraspSelector(const ArmModel& arm, const Pose& X_WB, const Wsg50Geometry& gripper,
                             GraspSelectorOptions options)
    : X_WB_(X_WB),
      gripper_(gripper),
      options_(options),
      ik_(ArmKinematics(ShrunkLimits(arm, options.joint_margin)), options.ik),
      tracker_(ArmKinematics(ShrunkLimits(arm, options.joint_margin)),
               WithoutRestarts(options.ik)) {
  std::string why;
  KG_CHECK_ARG(options_.IsValid(&why), "invalid GraspSelectorOptions: ", why);
  KG_CHECK_ARG(gripper_.IsValid(&why), "invalid gripper geometry: ", why);
}

double GraspSelector::TableDistance(const Grasp& grasp, const Pose& X_WG, double standoff,
                                    const TablePlane& table_W) const {
  const double opening = std::min(grasp.opening, gripper_.max_opening);
  double lowest = std::numeric_limits<double>::infinity();
  for (const OrientedBox& box_G :
       {gripper_.PalmBox(standoff), gripper_.FingerBox(Finger::kA, opening, standoff),
        gripper_.FingerBox(Finger::kB, opening, standoff)}) {
    const Eigen::Matrix<double, 3, 8> corners_W = X_WG * box_G.Corners();
    for (int c = 0; c < 8; ++c) lowest = std::min(lowest, table_W.signedDistance(corners_W.col(c)));
  }
  return lowest;
}

bool GraspSelector::Cluttered(const Grasp& grasp, const Pose& X_WG, double standoff,
                              const Eigen::Matrix3Xf& obstacles_W) const {
  if (obstacles_W.cols() == 0) return false;
  const double opening = std::min(grasp.opening, gripper_.max_opening);
  const OrientedBox boxes[3] = {gripper_.PalmBox(standoff),
                                gripper_.FingerBox(Finger::kA, opening, standoff),
                                gripper_.FingerBox(Finger::kB, opening, standoff)};
  const Pose X_GW = X_WG.inverse();
  for (Eigen::Index i = 0; i < obstacles_W.cols(); ++i) {
    const Eigen::Vector3d p_G = X_GW * obstacles_W.col(i).cast<double>();
    for (const OrientedBox& box : boxes) {
      if (box.Contains(p_G, options_.clutter_margin)) return true;
    }
  }
  return false;
}

GraspSelection GraspSelector::Select(const ObjectModel& model, const Pose& X_WO,
                                     const TablePlane& table_W, const JointVector& q_now,
                                     const Eigen::Matrix3Xf& obstacles_W, std::mt19937& rng) const {
  const auto t0 = std::chrono::steady_clock::now();
  GraspSelection out;
  GraspSelectionStats& st = out.stats;
  const Eigen::Vector3d down_W = -table_W.normal().normalized();
  const Eigen::Matrix3d R_WT_now = (X_WB_ * ik_.kinematics().ToolPose(q_now)).linear();
  const int yaws = model.symmetry() == Symmetry::kContinuousZ ? options_.yaw_samples : 1;
  const GraspSet& set = *model.grasps;

  std::vector<Candidate> candidates;
  candidates.reserve(set.size() * yaws);
  for (size_t g = 0; g < set.size(); ++g) {
    for (int k = 0; k < yaws; ++k) {
      Candidate c;
      c.grasp = static_cast<int>(g);
      c.yaw = 2.0 * M_PI * k / yaws;
      c.X_WG = X_WO *
               MakePose(AxisAngle(Eigen::Vector3d::UnitZ(), c.yaw), Eigen::Vector3d::Zero()) *
               set[g].X_OG;
      c.approach_angle = AngleBetween(c.X_WG.linear().col(2), down_W);
      c.bin = static_cast<int>(c.approach_angle / options_.approach_bin_rad);
      c.score = set[g].score;
      c.wrist_turn = RotationAngle(R_WT_now, c.X_WG.linear());
      candidates.push_back(c);
    }
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) {
                     if (a.bin != b.bin) return a.bin < b.bin;
                     if (a.score != b.score) return a.score > b.score;
                     return a.wrist_turn < b.wrist_turn;
                   });
  st.candidates = static_cast<int>(candidates.size());

  const Pose X_BW = X_WB_.inverse();
  const Pose X_OW = X_WO.inverse();
  for (const Candidate& c : candidates) {
    if (st.ik_checks >= options_.max_ik_candidates) break;
    const Grasp& stored = set[c.grasp];
    const double standoff = std::max(stored.standoff, options_.min_standoff);
    if (TableDistance(stored, c.X_WG, standoff, table_W) < options_.table_clearance) {
      ++st.rejected_table;
      continue;
    }
    if (Cluttered(stored, c.X_WG, standoff, obstacles_W)) {
      ++st.rejected_clutter;
      continue;
    }
    ++st.ik_checks;
    const Pose X_WP = c.X_WG * Translation(Eigen::Vector3d(0.0, 0.0, -standoff));
    const double lift =
        LiftHeight(options_.lift, SwingRadius(*model.collision, X_OW * c.X_WG.translation()),
                   table_W.signedDistance(c.X_WG.translation()));
    const Pose X_WL = Translation(lift * Eigen::Vector3d::UnitZ()) * c.X_WG;
    SelectedGrasp s;
    if (!ik_.WithinWorkspace(X_BW * c.X_WG) || !ik_.WithinWorkspace(X_BW * X_WP)) {
      ++st.rejected_ik;
      continue;
    }
    const IkResult pre = ik_.Solve(X_BW * X_WP, q_now, rng);
    if (!pre.success() ||
        !TrackLine(tracker_, X_BW * X_WP, X_BW * c.X_WG, pre.q, rng, &s.q_grasp) ||
        !TrackLine(tracker_, X_BW * c.X_WG, X_BW * X_WL, s.q_grasp, rng, &s.q_lift)) {
      ++st.rejected_ik;
      continue;
    }
    s.grasp_index = c.grasp;
    s.yaw = c.yaw;
    s.grasp = stored;
    const Eigen::Matrix3d R_yaw = AxisAngle(Eigen::Vector3d::UnitZ(), c.yaw);
    s.grasp.X_OG = MakePose(R_yaw, Eigen::Vector3d::Zero()) * stored.X_OG;
    s.grasp.contact_a_O = R_yaw * stored.contact_a_O;
    s.grasp.contact_b_O = R_yaw * stored.contact_b_O;
    s.grasp.normal_a_O = R_yaw * stored.normal_a_O;
    s.grasp.normal_b_O = R_yaw * stored.normal_b_O;
    s.X_WG = c.X_WG;
    s.X_WP = X_WP;
    s.X_WL = X_WL;
    s.standoff = standoff;
    s.lift_height = lift;
    s.approach_angle = c.approach_angle;
    s.q_pregrasp = pre.q;
    out.selected = s;
    break;
  }
  if (!out.selected) {
    out.reason = std::to_string(st.candidates) +
                 " candidates: " + std::to_string(st.rejected_table) + " hit the table, " +
                 std::to_string(st.rejected_clutter) + " hit other objects, " +
                 std::to_string(st.rejected_ik) + " out of reach within the joint limits";
    if (st.ik_checks >= options_.max_ik_candidates) {
      out.reason += " (stopped after " + std::to_string(options_.max_ik_candidates) + " IK checks)";
    }
  }
  st.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace kg
