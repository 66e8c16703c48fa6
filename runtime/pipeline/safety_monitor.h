#pragma once
// The safety invariants of every control step, checked by the pipeline:
//
//   joint position  commanded and measured joints within the LWR 4 ranges
//   joint velocity  the commanded step over one control period, and the
//                   measured joint speeds, within the LWR 4 speeds
//   table           no commanded gripper part (palm, fingers at the current
//                   opening) and no arm frame from the elbow on below the
//                   perceived table plane
//   grip force      the commanded force limit and the measured grip force
//                   within the WSG 50's 80 N
//
// A command that would break an invariant is refused by CheckCommand (the
// pipeline does not send it and stops); a measured state that breaks one is
// counted. Both are violations in the report. The monitor does not allocate.

#include <array>
#include <cstdint>
#include <string>

#include "runtime/arm/arm_kinematics.h"
#include "runtime/arm/safety_limits.h"
#include "runtime/grasp/wsg50_geometry.h"
#include "runtime/pipeline/grasp_selector.h"

namespace kg {

enum class SafetyInvariant { kJointPosition = 0, kJointVelocity, kTable, kGripForce };
inline constexpr int kNumSafetyInvariants = 4;
// "joint position", "joint velocity", "table", "grip force".
const char* ToString(SafetyInvariant invariant);

struct SafetyReport {
  std::int64_t checks = 0;  // control steps checked (command and measured state)
  std::array<int, kNumSafetyInvariants> violations{};  // per SafetyInvariant
  std::string first;  // the first violation, one line (empty when none)

  int total() const;
  int count(SafetyInvariant i) const { return violations[static_cast<int>(i)]; }
};

class SafetyMonitor {
 public:
  // `kinematics`: the arm (tool frame = grasp centre), `X_WB` its base.
  // Throws kg::ArgumentError for invalid limits or gripper geometry.
  SafetyMonitor(const SafetyLimits& limits, const ArmKinematics& kinematics, const Pose& X_WB,
                const Wsg50Geometry& gripper);

  // Starts an episode: clears the report; `q` (rad) is the arm's current
  // command, the origin of the first commanded step. No table is known yet
  // (the table invariant holds trivially until SetTable).
  void Begin(const JointVector& q);
  // The table plane as perceived (n up, world frame).
  void SetTable(const TablePlane& table_W);

  // A joint command `q` (rad) sent `dt` seconds after the last accepted one,
  // the arm measured at `q_measured`, the fingers at `opening` metres. The
  // step is within the speeds when one period at the LWR 4 speeds covers it
  // from the last accepted command or from where the arm is (a command that
  // takes up a push's deflection moves nothing). False (counted) when it
  // breaks an invariant; the caller must not send it.
  bool CheckCommand(const JointVector& q, const JointVector& q_measured, double dt, double opening);
  // The arm took the command `q`: the origin of the next step.
  void Accepted(const JointVector& q) { q_accepted_ = q; }
  // A gripper command's force limit (N). False (counted) above the limit.
  bool CheckGripCommand(double force_limit);
  // The measured state after a control period: joints (rad), joint speeds
  // (rad/s), grip force (N). Violations are counted.
  void CheckMeasured(const JointVector& q, const JointVector& v, double grip_force);

  const SafetyReport& report() const { return report_; }
  // The latest violation, one line (empty when none).
  const std::string& last_violation() const { return last_; }
  const SafetyLimits& limits() const { return limits_; }

 private:
  void Count(SafetyInvariant i, const std::string& what);
  // The lowest signed distance (m) to the table of the gripper and the arm
  // frames from the elbow on, for joints q and opening.
  double TableDistance(const JointVector& q, double opening) const;

  SafetyLimits limits_;
  ArmKinematics kinematics_;
  Pose X_WB_;
  Wsg50Geometry gripper_;
  bool has_table_ = false;
  TablePlane table_W_;
  JointVector q_accepted_ = JointVector::Zero();
  SafetyReport report_;
  std::string last_;
};

}  // namespace kg
