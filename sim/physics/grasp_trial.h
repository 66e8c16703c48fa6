#pragma once
// Kinematic execution of one grasp in the simulated world: IK to the
// pre-grasp pose, a straight approach along z_G, close the fingers at a force
// limit, lift straight up; then check that the object came up with the
// gripper (an object symmetric about z at the first reachable yaw of the
// grasp about its axis). The arm follows joint-space waypoints computed by IK (no
// reaching dynamics); MuJoCo does the contacts, friction and lifting.

#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "runtime/arm/ik_solver.h"
#include "runtime/grasp/grasp.h"
#include "runtime/grasp/grasp_set.h"
#include "runtime/grasp/lift_rule.h"
#include "sim/physics/sim_world.h"

namespace kg {

struct GraspTrialOptions {
  LiftRule lift;                 // straight up in W once closed, this high for the grasp
  double min_standoff = 0.08;    // m, pre-grasp distance along -z_G when the grasp's is shorter
  double approach_speed = 0.05;  // m/s of the tool on the approach and the lift
  double joint_speed_fraction = 0.3;  // of each joint's velocity limit, free move to the pre-grasp
  double grip_force = 40.0;           // N per finger (the WSG 50 gives up to 80)
  double opening_margin = 0.01;       // m added to the grasp's opening (clamped to the stroke)
  double close_timeout = 1.5;         // s allowed for the fingers to stop
  double settle_time = 0.3;           // s at rest before the trial and after moves
  double hold_time = 0.5;             // s at the top of the lift before measuring
  double waypoint_spacing = 0.005;    // m between IK waypoints on straight tool paths
  double max_joint_jump = 0.25;  // rad between neighbouring waypoints (more: IK changed branch)
  double lifted_fraction = 0.9;  // the gripper must rise by this fraction of the lift height
                                 // and the object slip at most (1 - it) x the lift height
                                 // relative to the pads
  int yaw_samples = 12;          // yaws about z_O tried for an object symmetric about z (the
                                 // stored one first, then by increasing turn) until the
                                 // pre-grasp, approach and lift are reachable (>= 1)
  IkOptions ik;                  // solver for the pre-grasp (restarts) and the waypoints

  bool IsValid(std::string* error = nullptr) const;
};

enum class GraspOutcome {
  kLifted,       // the object rose with the gripper, clear of the table
  kTilted,       // it came up at the grasp but pivoted about the fingers and still touches the
                 // table (a plate pinched at its rim: its far edge stays down)
  kNotLifted,    // executed, but the object stayed behind or fell
  kUnreachable,  // the pre-grasp, grasp or lift path has no IK solution within the limits
};

const char* ToString(GraspOutcome outcome);

struct GraspTrialResult {
  GraspOutcome outcome = GraspOutcome::kUnreachable;
  std::string reason;            // one line: what happened
  double object_rise = 0.0;      // m, rise of the object's material point at the grasp centre
                                 // (after the lift minus before it; less when it turns about
                                 // the pinch)
  double pinch_slip = 0.0;       // m, least displacement relative to the tool frame, over the
                                 // lift, of the object's material points on the pad faces at
                                 // closing: what decides "lifted" with gripper_rise and
                                 // object_on_table
  double origin_rise = 0.0;      // m, rise of the object frame's origin (less when it tilts)
  double yaw = 0.0;              // rad about z_O the grasp was turned by (0 unless the
                                 // object is symmetric about z and the stored yaw unreachable)
  double lift_height = 0.0;      // m, the LiftRule's for this grasp
  double tilt = 0.0;             // rad, rotation of the object over the lift
  double gripper_rise = 0.0;     // m, measured tool origin z over the same interval
  double object_shift = 0.0;     // m, object displacement during approach and closing (pushing)
  double width_closed = 0.0;     // m, finger opening after closing
  double width_final = 0.0;      // m, finger opening at the end
  bool holding = false;          // Gripper::holding() at the end
  int finger_contacts = 0;       // finger-object contacts at the end
  bool object_on_table = false;  // the object still touches the table at the end (a plate
                                 // lifted by its rim tilts and keeps its far edge down)
  bool table_contact = false;    // the arm or gripper touched the table during the trial
  double sim_time = 0.0;         // s of simulated time used by the trial
  double wall_time = 0.0;        // s of wall-clock time
  std::int64_t steps = 0;        // physics steps

  bool lifted() const { return outcome == GraspOutcome::kLifted; }
};

// Executes `grasp` (tool frame in the object frame of object `object`, at the
// pose physics holds for it when the trial starts) from the arm's current
// configuration. `rng` feeds the IK restarts. Throws kg::ArgumentError for
// invalid options, an object index out of range or an opening beyond the
// stroke.
GraspTrialResult RunGraspTrial(SimWorld& world, int object, const Grasp& grasp,
                               const GraspTrialOptions& options, std::mt19937& rng);

// Trials of a range of grasps of one object's set.
struct GraspTrials {
  int first = 0;                          // index into the set of the first grasp tried
  int last = -1;                          // index of the last one
  std::vector<GraspTrialResult> results;  // grasp first + i at i, in the order tried

  int count(GraspOutcome outcome) const;
};

// Called after each trial with the trials so far (the last one at the back).
using GraspTrialsProgress = std::function<void(const GraspTrials& so_far)>;

// Runs RunGraspTrial for grasps first..last of `grasps` on scene object
// `object`, each in a fresh SimWorld of `scene` with the KUKA LWR 4 carrying
// world_options.gripper, from the arm's home configuration; `rng` feeds every
// trial's IK restarts in turn. Throws kg::ArgumentError unless
// 0 <= first <= last < grasps.size(), and for what RunGraspTrial rejects.
GraspTrials RunGraspTrials(const Scene& scene, int object, const GraspSet& grasps, int first,
                           int last, const SimWorldOptions& world_options,
                           const GraspTrialOptions& options, std::mt19937& rng,
                           const GraspTrialsProgress& progress = {});

}  // namespace kg
