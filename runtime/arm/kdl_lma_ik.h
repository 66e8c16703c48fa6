#pragma once
// Baseline IK: orocos KDL's Levenberg-Marquardt solver (ChainIkSolverPos_LMA)
// on the same chain. It ignores joint limits; benchmarks compare IkSolver
// against it.

#include <memory>

#include "runtime/arm/arm_model.h"

namespace kg {

class KdlLmaIk {
 public:
  explicit KdlLmaIk(const ArmModel& model);
  ~KdlLmaIk();
  KdlLmaIk(const KdlLmaIk&) = delete;
  KdlLmaIk& operator=(const KdlLmaIk&) = delete;

  // Solves ToolPose(q) = X_BT (tool in base) from q_seed with KDL's default
  // task weights L = [1 1 1 0.01 0.01 0.01] and eps 1e-5. Returns true when KDL reports success;
  // `q_out` (rad) may lie outside the joint limits.
  bool Solve(const Pose& X_BT, const JointVector& q_seed, JointVector& q_out);

 private:
  struct Kdl;
  std::unique_ptr<Kdl> kdl_;
};

}  // namespace kg
