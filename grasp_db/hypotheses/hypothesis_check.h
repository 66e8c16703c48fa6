#pragma once
// Checking one grasp hypothesis against the object: the opening must fit the
// WSG 50's stroke and the gripper, swept along its approach from the
// pre-grasp pose, must not collide. When exactly one finger collides, the
// paper's rule (after GraspIt!) shifts the gripper along the closing axis,
// towards the colliding finger's side, by up to the distance from the free
// finger to the object in that direction (and never more than the opening):
// the first shift with no collision is kept. A rim hypothesis (fingers
// astride an edge, e.g. a plate's rim) whose fingers collide first backs off
// along -z_G, up to rim_retreat, to the deepest placement that is free: the
// fingers stay astride the edge, with their tips just clear of the surface
// (and of the support plane, when the checker has one).

#include "grasp_db/hypotheses/finger_closing.h"
#include "grasp_db/hypotheses/grasp_hypothesis.h"
#include "grasp_db/hypotheses/gripper_collision_checker.h"

namespace kg {

enum class HypothesisVerdict {
  kKept,                // collision-free as placed
  kKeptShifted,         // one finger collided; the shift rule found a free placement
  kKeptRetreated,       // a rim hypothesis's fingers collided; backing off along -z_G freed them
  kTooWide,             // needs an opening beyond the stroke
  kPalmCollides,        // the palm (swept from the pre-grasp pose) hits the object
  kBothFingersCollide,  // dropped, as in the paper
  kOneFingerCollides,   // one finger hits and no shift (or no shift rule) frees it
};

const char* ToString(HypothesisVerdict v);

struct HypothesisCheckOptions {
  double standoff = 0.06;       // metres: the pre-grasp pose is this far back along -z_G; the
                                // gripper's parts are checked swept over that distance
  bool shift_rule = true;       // apply the one-fingertip shift rule
  double shift_step = 0.002;    // metres between tried shifts
  double rim_retreat = 0.02;    // metres a rim hypothesis may back off along -z_G (0 = never)
  double retreat_step = 0.001;  // metres between tried retreats
  PadRays pad;                  // rays that measure the free finger's distance to the object

  bool IsValid(std::string* error) const;
};

struct HypothesisCheck {
  HypothesisVerdict verdict = HypothesisVerdict::kTooWide;
  Pose X_OG = Pose::Identity();  // the hypothesis's pose, shifted when verdict is kKeptShifted
  double shift = 0.0;            // signed metres along x_G that the rule moved the gripper
  double retreat = 0.0;          // metres the rim rule backed the gripper off along -z_G
  int placements = 0;            // gripper placements tested (up to 3 FCL box queries each)
  bool kept() const {
    return verdict == HypothesisVerdict::kKept || verdict == HypothesisVerdict::kKeptShifted ||
           verdict == HypothesisVerdict::kKeptRetreated;
  }
};

HypothesisCheck CheckHypothesis(const GraspHypothesis& hypothesis,
                                const GripperCollisionChecker& checker, const ObjectRayCaster& rays,
                                const HypothesisCheckOptions& options);

}  // namespace kg
