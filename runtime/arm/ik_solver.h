#pragma once
// Inverse kinematics that respects joint limits: damped least squares
// (Levenberg-Marquardt damping, adapted per step) on the tool pose error,
// with joints clamped to their limits and held there when the step pushes
// them outward (an active set), and random restarts inside the limits when
// an attempt stalls. A reachability query for a tool pose is the same solve.

#include <random>
#include <string>

#include "runtime/arm/arm_kinematics.h"

namespace kg {

struct IkOptions {
  double position_tolerance = 1e-4;     // m, tool origin error to accept
  double orientation_tolerance = 1e-3;  // rad, tool rotation error to accept
  int max_iterations = 150;             // per attempt
  int max_restarts = 30;                // random restarts after the seeded attempt
  double initial_damping = 1e-2;        // lambda^2 of the first step (m^2)
  double orientation_weight = 0.3;      // m per rad: weight of the rotation error against position
  double max_step = 0.4;                // rad, largest joint change per iteration
  double limit_margin = 1e-4;           // rad, solutions stay this far inside the limits

  bool IsValid(std::string* error = nullptr) const;
};

enum class IkStatus {
  kConverged,       // within both tolerances, inside the limits
  kOutOfWorkspace,  // rejected before iterating: the wrist centre is out of reach
  kNotConverged,    // every attempt ended above tolerance
};

const char* ToString(IkStatus status);

struct IkResult {
  IkStatus status = IkStatus::kNotConverged;
  JointVector q = JointVector::Zero();  // rad; the best solution found (inside the limits)
  double position_error = 0.0;          // m, |p_BT(q) - p_target|
  double orientation_error = 0.0;       // rad, angle of R_BT(q)^T R_target
  int iterations = 0;                   // over all attempts
  int attempts = 0;                     // 1 + restarts used

  bool success() const { return status == IkStatus::kConverged; }
};

class IkSolver {
 public:
  // Throws kg::ArgumentError when `options` is not valid.
  explicit IkSolver(ArmKinematics kinematics, IkOptions options = {});

  const ArmKinematics& kinematics() const { return kinematics_; }
  const IkOptions& options() const { return options_; }

  // Joint positions q (inside the limits) with ToolPose(q) = X_BT (tool in
  // the base frame), starting from `q_seed` (clamped into the limits), then
  // from random configurations drawn from `rng`.
  IkResult Solve(const Pose& X_BT, const JointVector& q_seed, std::mt19937& rng) const;

  // Reachability of a tool pose: true when Solve converges. `q_out`, when
  // given, receives the solution.
  bool IsReachable(const Pose& X_BT, const JointVector& q_seed, std::mt19937& rng,
                   JointVector* q_out = nullptr) const;

  // Cheap necessary condition: the wrist centre implied by X_BT lies within
  // the upper and lower arm's reach of the shoulder (false means unreachable;
  // true proves nothing). Applies to chains with a1 = a7 = 0 (the LWR), and
  // returns true for others.
  bool WithinWorkspace(const Pose& X_BT) const;

 private:
  // One damped-least-squares descent from q (in/out); counts iterations in
  // `best` and keeps there the lowest weighted cost seen (`best_cost`).
  // Returns true on convergence (then `best` holds q).
  bool Descend(const Pose& X_BT, JointVector& q, IkResult& best, double& best_cost) const;

  ArmKinematics kinematics_;
  IkOptions options_;
  JointVector lower_;  // limits shrunk by the margin
  JointVector upper_;
  double reach_ = 0.0;  // m, bound on |p_shoulder - p_wrist| (sum of link 2..6 lengths)
};

}  // namespace kg
