#include "grasp_db/hypotheses/hypothesis_check.h"

#include <algorithm>

#include "runtime/common/error.h"

namespace kg {

const char* ToString(HypothesisVerdict v) {
  switch (v) {
    case HypothesisVerdict::kKept:
      return "kept";
    case HypothesisVerdict::kKeptShifted:
      return "kept_shifted";
    case HypothesisVerdict::kKeptRetreated:
      return "kept_retreated";
    case HypothesisVerdict::kTooWide:
      return "too_wide";
    case HypothesisVerdict::kPalmCollides:
      return "palm_collides";
    case HypothesisVerdict::kBothFingersCollide:
      return "both_fingers_collide";
    case HypothesisVerdict::kOneFingerCollides:
      return "one_finger_collides";
  }
  return "unknown";
}

bool HypothesisCheckOptions::IsValid(std::string* error) const {
  auto fail = [&](const char* m) {
    if (error) *error = m;
    return false;
  };
  if (!(standoff >= 0.0)) return fail("standoff must be >= 0");
  if (!(shift_step > 0.0)) return fail("shift_step must be positive");
  if (!(rim_retreat >= 0.0)) return fail("rim_retreat must be >= 0");
  if (!(retreat_step > 0.0)) return fail("retreat_step must be positive");
  return pad.IsValid(error);
}

HypothesisCheck CheckHypothesis(const GraspHypothesis& hyp, const GripperCollisionChecker& checker,
                                const ObjectRayCaster& rays,
                                const HypothesisCheckOptions& options) {
  std::string why;
  KG_CHECK_ARG(options.IsValid(&why), "invalid options: ", why);
  const Wsg50Geometry& gripper = checker.gripper();
  HypothesisCheck out;
  out.X_OG = hyp.X_OG;
  if (!(hyp.opening > 0.0) || hyp.opening > gripper.max_opening) {
    out.verdict = HypothesisVerdict::kTooWide;
    return out;
  }
  const GripperCollision c = checker.Check(hyp.X_OG, hyp.opening, options.standoff);
  out.placements = 1;
  if (!c.any()) {
    out.verdict = HypothesisVerdict::kKept;
    return out;
  }
  if (c.palm) {
    out.verdict = HypothesisVerdict::kPalmCollides;
    return out;
  }
  if (hyp.rim) {
    for (double s = options.retreat_step; s <= options.rim_retreat + 1e-12;
         s += options.retreat_step) {
      const Pose X = hyp.X_OG * Translation(Eigen::Vector3d(0.0, 0.0, -s));
      ++out.placements;
      if (checker.Check(X, hyp.opening, options.standoff).any()) continue;
      out.verdict = HypothesisVerdict::kKeptRetreated;
      out.X_OG = X;
      out.retreat = s;
      return out;
    }
  }
  if (c.finger_a && c.finger_b) {
    out.verdict = HypothesisVerdict::kBothFingersCollide;
    return out;
  }
  out.verdict = HypothesisVerdict::kOneFingerCollides;
  if (!options.shift_rule) return out;

  // Move towards the colliding finger's side: -x_G when A collides, +x_G when B does.
  const Finger free_finger = c.finger_a ? Finger::kB : Finger::kA;
  const double direction = c.finger_a ? -1.0 : 1.0;
  const auto gap =
      CloseFinger(rays, gripper, hyp.X_OG, hyp.opening, free_finger, hyp.opening, options.pad);
  const double max_shift = gap ? std::min(gap->travel, hyp.opening) : hyp.opening;
  const Eigen::Vector3d x_O = hyp.X_OG.linear().col(0);
  const Finger hit_finger = c.finger_a ? Finger::kA : Finger::kB;
  for (double s = options.shift_step; s <= max_shift + 1e-12; s += options.shift_step) {
    Pose X = hyp.X_OG;
    X.translation() += direction * s * x_O;
    ++out.placements;
    // The colliding finger first: most shifts fail there, and cheaply.
    if (checker.FingerCollides(X, hit_finger, hyp.opening, options.standoff)) continue;
    if (checker.FingerCollides(X, free_finger, hyp.opening, options.standoff))
      break;  // now the free one hits
    if (checker.PalmCollides(X, options.standoff)) continue;
    out.verdict = HypothesisVerdict::kKeptShifted;
    out.X_OG = X;
    out.shift = direction * s;
    return out;
  }
  return out;
}

}  // namespace kg
