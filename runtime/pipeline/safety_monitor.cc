#include "runtime/pipeline/safety_monitor.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "runtime/common/error.h"

namespace kg {

const char* ToString(SafetyInvariant invariant) {
  switch (invariant) {
    case SafetyInvariant::kJointPosition:
      return "joint position";
    case SafetyInvariant::kJointVelocity:
      return "joint velocity";
    case SafetyInvariant::kTable:
      return "table";
    case SafetyInvariant::kGripForce:
      return "grip force";
  }
  return "?";
}

int SafetyReport::total() const {
  int n = 0;
  for (const int v : violations) n += v;
  return n;
}

SafetyMonitor::SafetyMonitor(const SafetyLimits& limits, const ArmKinematics& kinematics,
                             const Pose& X_WB, const Wsg50Geometry& gripper)
    : limits_(limits), kinematics_(kinematics), X_WB_(X_WB), gripper_(gripper) {
  std::string why;
  KG_CHECK_ARG(limits_.IsValid(&why), "invalid SafetyLimits: ", why);
  KG_CHECK_ARG(gripper_.IsValid(&why), "invalid Wsg50Geometry: ", why);
}

void SafetyMonitor::Begin(const JointVector& q) {
  report_ = SafetyReport();
  last_.clear();
  has_table_ = false;
  q_accepted_ = q;
}

void SafetyMonitor::SetTable(const TablePlane& table_W) {
  table_W_ = table_W;
  has_table_ = true;
}

void SafetyMonitor::Count(SafetyInvariant i, const std::string& what) {
  ++report_.violations[static_cast<int>(i)];
  last_ = std::string(ToString(i)) + ": " + what;
  if (report_.first.empty()) report_.first = last_;
}

double SafetyMonitor::TableDistance(const JointVector& q, double opening) const {
  const Pose X_WT = X_WB_ * kinematics_.ToolPose(q);
  double lowest = std::numeric_limits<double>::infinity();
  auto lowest_of = [&](const OrientedBox& box_T) {
    const Eigen::Matrix<double, 3, 8> c = X_WT * box_T.Corners();
    for (int k = 0; k < 8; ++k) lowest = std::min(lowest, table_W_.signedDistance(c.col(k)));
  };
  lowest_of(gripper_.PalmBox());
  const double w = std::clamp(opening, 0.0, gripper_.max_opening);
  lowest_of(gripper_.FingerBox(Finger::kA, w));
  lowest_of(gripper_.FingerBox(Finger::kB, w));
  const std::array<Pose, kArmDof + 1> frames = kinematics_.LinkFrames(q);
  for (int k = 3; k <= kArmDof; ++k) {
    lowest = std::min(lowest, table_W_.signedDistance(X_WB_ * frames[k].translation()));
  }
  return lowest;
}

bool SafetyMonitor::CheckCommand(const JointVector& q, const JointVector& q_measured, double dt,
                                 double opening) {
  ++report_.checks;
  const SafetyLimits& s = limits_;
  for (int k = 0; k < kArmDof; ++k) {
    if (!std::isfinite(q[k]) || q[k] < s.joints.lower[k] - s.position_tolerance ||
        q[k] > s.joints.upper[k] + s.position_tolerance) {
      std::ostringstream w;
      w << "commanded joint " << k + 1 << " at " << q[k] * 180.0 / M_PI << " deg";
      Count(SafetyInvariant::kJointPosition, w.str());
      return false;
    }
    const double speed =
        std::min(std::abs(q[k] - q_accepted_[k]), std::abs(q[k] - q_measured[k])) / dt;
    if (!(speed <= s.joints.max_velocity[k] + s.velocity_tolerance)) {
      std::ostringstream w;
      w << "commanded joint " << k + 1 << " step " << speed * 180.0 / M_PI << " deg/s, limit "
        << s.joints.max_velocity[k] * 180.0 / M_PI << " deg/s";
      Count(SafetyInvariant::kJointVelocity, w.str());
      return false;
    }
  }
  if (has_table_) {
    const double d = TableDistance(q, opening);
    if (d < s.table_clearance) {
      std::ostringstream w;
      w << "commanded pose " << -1000.0 * d << " mm below the table";
      Count(SafetyInvariant::kTable, w.str());
      return false;
    }
  }
  return true;
}

bool SafetyMonitor::CheckGripCommand(double force_limit) {
  ++report_.checks;
  if (!(force_limit > 0.0 && force_limit <= limits_.max_grip_force)) {
    Count(SafetyInvariant::kGripForce,
          "commanded force limit " + std::to_string(force_limit) + " N");
    return false;
  }
  return true;
}

void SafetyMonitor::CheckMeasured(const JointVector& q, const JointVector& v, double grip_force) {
  ++report_.checks;
  const SafetyLimits& s = limits_;
  for (int k = 0; k < kArmDof; ++k) {
    if (q[k] < s.joints.lower[k] - s.position_tolerance ||
        q[k] > s.joints.upper[k] + s.position_tolerance) {
      std::ostringstream w;
      w << "measured joint " << k + 1 << " at " << q[k] * 180.0 / M_PI << " deg";
      Count(SafetyInvariant::kJointPosition, w.str());
    }
    if (!(std::abs(v[k]) <= s.joints.max_velocity[k] + s.velocity_tolerance)) {
      std::ostringstream w;
      w << "measured joint " << k + 1 << " speed " << v[k] * 180.0 / M_PI << " deg/s";
      Count(SafetyInvariant::kJointVelocity, w.str());
    }
  }
  if (!(std::abs(grip_force) <= s.max_grip_force)) {
    Count(SafetyInvariant::kGripForce, "measured grip force " + std::to_string(grip_force) + " N");
  }
}

}  // namespace kg
