#pragma once
// The paper's reach: the object's CDS model (Shukla & Billard 2012, from its
// bundle's /cds) driven by CdsController in the grasp frame G. Position: the
// controller's velocity (master on the tangent plane, slave on the approach
// axis coupled to it), integrated over the pipeline's period; orientation:
// the controller's slerp from the start orientation to the grasp's, at the
// grasp's within align_distance of the grasp centre.
//
// Beyond the paper: the commanded speed is capped at max_speed (the whole
// velocity is scaled, so the coupling's direction is kept), because the
// dynamics are learned from demonstrations of human speed and the arm
// follows joint targets at bounded joint speeds.

#include <optional>
#include <string>

#include "runtime/dynamics/cds_controller.h"
#include "runtime/pipeline/reach_generator.h"

namespace kg {

struct CdsReachOptions {
  double max_speed = 0.25;       // m/s cap of the commanded tool speed
  double align_distance = 0.05;  // m from the grasp centre where the orientation is the grasp's
  double dt = 0.001;  // s, the controller's look-ahead of the coupling (the control period)

  bool IsValid(std::string* error) const;
};

class CdsReachGenerator : public ReachGenerator {
 public:
  explicit CdsReachGenerator(CdsReachOptions options = {});
  const char* name() const override { return "cds"; }
  void Start(const ObjectModel& object, const Pose& X_GT, double standoff) override;
  Pose Next(const Pose& X_GT, double dt) override;

 private:
  CdsReachOptions options_;
  std::optional<CdsController> controller_;  // of the object being reached
  CdsReach reach_;
};

}  // namespace kg
