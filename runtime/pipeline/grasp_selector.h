#pragma once
// Grasp selection: the grasps of a detected object in the world frame,
// ranked by the paper's rule (the approach most opposite to the table
// normal), and the first that the arm can execute:
//   - the gripper (palm and fingers, swept back over the pre-grasp standoff)
//     stays clear of the table plane;
//   - no point of the rest of the scene (other clusters) lies in that volume;
//   - IK finds joint positions inside the joint limits (shrunk by a margin)
//     for the pre-grasp, the grasp and the lift pose, on one IK branch; the
//     lift is the LiftRule's for the grasp (high enough for the object to
//     clear the table however it swings about the fingers).
// For an object symmetric about z, the yaw of a grasp about the object axis
// is free: each grasp is tried at yaw_samples yaws.
//
// Ranking: approach angle to -n (table normal n) in bins of
// approach_bin_rad, then grasp score (higher first), then the rotation
// between the tool's current orientation and the grasp's (smaller first, so
// of equivalent yaws the one that turns the wrist least is tried first).

#include <Eigen/Geometry>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "runtime/arm/ik_solver.h"
#include "runtime/grasp/lift_rule.h"
#include "runtime/grasp/wsg50_geometry.h"
#include "runtime/pipeline/object_model.h"

namespace kg {

// The table as a plane n . p + d = 0 in the world, n the unit normal
// pointing up (away from the table top).
using TablePlane = Eigen::Hyperplane<double, 3>;

struct GraspSelectorOptions {
  int yaw_samples = 12;            // yaws tried per grasp of a z-symmetric object (>= 1)
  double approach_bin_rad = 0.17;  // ranking bin of the approach angle to -n, radians (10 deg)
  double min_standoff = 0.08;      // m: pre-grasp distance when the grasp's own is shorter
  LiftRule lift;                   // how high the lift goes: its end pose must be reachable too
  double table_clearance = 0.005;  // m the gripper keeps above the table plane
  double clutter_margin = 0.005;   // m around the gripper boxes for scene points of other objects
  double joint_margin = 0.05;      // rad the selected configurations keep inside each joint limit
  int max_ik_candidates = 40;      // candidates given to IK before giving up
  IkOptions ik = [] {              // pre-grasp solve (restarts), grasp and lift (seeded, none)
    IkOptions o;
    o.max_restarts = 3;
    o.max_iterations = 100;
    return o;
  }();

  bool IsValid(std::string* error) const;
};

struct SelectedGrasp {
  int grasp_index = -1;         // into the object's grasp set
  double yaw = 0.0;             // rad about the object z axis applied to the stored grasp
  Grasp grasp;                  // the stored grasp turned by `yaw`, object frame
  Pose X_WG, X_WP, X_WL;        // grasp, pre-grasp and lift tool poses in W
  double standoff = 0.0;        // m, |X_WP - X_WG|
  double lift_height = 0.0;     // m, X_WL above X_WG (LiftRule)
  double approach_angle = 0.0;  // rad between the approach z_G and -n
  JointVector q_pregrasp, q_grasp, q_lift;  // rad, inside the shrunk limits
};

struct GraspSelectionStats {
  int candidates = 0;        // (grasp, yaw) pairs ranked
  int rejected_table = 0;    // the gripper would hit the table
  int rejected_clutter = 0;  // scene points of other objects in the gripper's way
  int rejected_ik = 0;       // no IK within the limits for a pose, or a branch change
  int ik_checks = 0;         // candidates given to IK
  double ms = 0.0;           // wall-clock milliseconds
};

struct GraspSelection {
  std::optional<SelectedGrasp> selected;
  GraspSelectionStats stats;
  std::string reason;  // why nothing was selected (empty on success)
};

class GraspSelector {
 public:
  // `arm`: the arm's model (tool frame = grasp centre), `X_WB` its base in
  // W. Throws kg::ArgumentError for invalid options or gripper geometry.
  GraspSelector(const ArmModel& arm, const Pose& X_WB, const Wsg50Geometry& gripper,
                GraspSelectorOptions options = {});

  // Selects a grasp of `model` at its estimated pose X_WO. `q_now` (rad) is
  // the arm's current configuration (the IK seed and the wrist-turn
  // reference). `obstacles_W` (3 x M, metres, W) are scene points that are
  // not the object (may be empty). `rng` feeds the IK restarts.
  GraspSelection Select(const ObjectModel& model, const Pose& X_WO, const TablePlane& table_W,
                        const JointVector& q_now, const Eigen::Matrix3Xf& obstacles_W,
                        std::mt19937& rng) const;

  const GraspSelectorOptions& options() const { return options_; }
  const IkSolver& ik() const { return ik_; }
  const Pose& X_WB() const { return X_WB_; }

 private:
  // Lowest signed distance (m) of the gripper's swept boxes at X_WG to the plane.
  double TableDistance(const Grasp& grasp, const Pose& X_WG, double standoff,
                       const TablePlane& table_W) const;
  bool Cluttered(const Grasp& grasp, const Pose& X_WG, double standoff,
                 const Eigen::Matrix3Xf& obstacles_W) const;

  Pose X_WB_;
  Wsg50Geometry gripper_;
  GraspSelectorOptions options_;
  IkSolver ik_;       // limits shrunk by joint_margin, restarts for the pre-grasp
  IkSolver tracker_;  // the same without restarts, seeded along the approach and the lift
};

}  // namespace kg
