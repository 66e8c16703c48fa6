#pragma once
// A reaching motion generator: the tool's next desired pose in the grasp
// frame G (origin at the grasp centre, z = approach), from the current one.
// The pipeline integrates it at the control rate and maps every target to
// joint positions by IK. Implementations: CdsReachGenerator (coupled
// dynamical systems, the paper's, learned per object) and LineReach (a
// baseline: to the pre-grasp point, then straight along the approach axis).

#include <memory>
#include <string>
#include <vector>

#include "runtime/geometry/pose.h"

namespace kg {

struct ObjectModel;

class ReachGenerator {
 public:
  virtual ~ReachGenerator() = default;
  virtual const char* name() const = 0;
  // Starts a reach for a grasp of `object` (kept by reference until the next
  // Start) from the tool pose X_GT (tool frame T in G) towards X_GT =
  // identity; `standoff` (m) is the pre-grasp distance back along -z_G that
  // the grasp needs free.
  virtual void Start(const ObjectModel& object, const Pose& X_GT, double standoff) = 0;
  // The desired tool pose `dt` seconds after X_GT (in G). Called once per
  // control period with the state the pipeline holds (re-read after a push).
  virtual Pose Next(const Pose& X_GT, double dt) = 0;
};

// Names MakeReachGenerator knows: "cds" (the paper's, the default) and
// "line" (the baseline).
const std::vector<std::string>& ReachGeneratorNames();

// The generator of that name with default options. Throws
// kg::ArgumentError naming the choices for any other name.
std::unique_ptr<ReachGenerator> MakeReachGenerator(const std::string& name);

}  // namespace kg
