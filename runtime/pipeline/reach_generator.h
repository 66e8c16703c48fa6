#pragma once
// A reaching motion generator: the tool's next desired pose in the grasp
// frame G (origin at the grasp centre, z = approach), from the current one.
// The pipeline integrates it at the control rate and maps every target to
// joint positions by IK. Implementations: CdsReach (coupled dynamical
// systems, the paper's) and LineReach (a baseline: to the pre-grasp point,
// then straight along the approach axis).

#include "runtime/geometry/pose.h"

namespace kg {

class ReachGenerator {
 public:
  virtual ~ReachGenerator() = default;
  virtual const char* name() const = 0;
  // Starts a reach from the tool pose X_GT (tool frame T in G) towards
  // X_GT = identity; `standoff` (m) is the pre-grasp distance back along -z_G
  // that the grasp needs free.
  virtual void Start(const Pose& X_GT, double standoff) = 0;
  // The desired tool pose `dt` seconds after X_GT (in G). Called once per
  // control period with the state the pipeline holds (re-read after a push).
  virtual Pose Next(const Pose& X_GT, double dt) = 0;
};

}  // namespace kg
