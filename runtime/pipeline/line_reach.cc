#include "runtime/pipeline/line_reach.h"

#include <algorithm>
#include <cmath>

#include "runtime/common/error.h"

namespace kg {

bool LineReachOptions::IsValid(std::string* error) const {
  if (gain > 0.0 && max_speed > 0.0 && approach_speed > 0.0 && switch_distance > 0.0) return true;
  if (error) *error = "gain, max_speed, approach_speed and switch_distance must be positive";
  return false;
}

LineReach::LineReach(LineReachOptions options) : options_(options) {
  std::string why;
  KG_CHECK_ARG(options_.IsValid(&why), "invalid LineReachOptions: ", why);
}

void LineReach::Start(const ObjectModel& /*object*/, const Pose& X_GT, double standoff) {
  KG_CHECK_ARG(standoff >= 0.0, "standoff must not be negative");
  standoff_ = standoff;
  start_rotation_ = Eigen::Quaterniond(X_GT.linear());
  start_distance_ = (X_GT.translation() - Eigen::Vector3d(0.0, 0.0, -standoff)).norm();
  on_line_ = start_distance_ <= options_.switch_distance;
}

Pose LineReach::Next(const Pose& X_GT, double dt) {
  const Eigen::Vector3d p = X_GT.translation();
  const Eigen::Vector3d p_pre(0.0, 0.0, -standoff_);
  if (!on_line_ && (p - p_pre).norm() <= options_.switch_distance) on_line_ = true;
  if (on_line_) {
    // Along the axis towards the origin, pulling any lateral offset in.
    Eigen::Vector3d v = -options_.gain * p;
    v.z() = std::min(options_.approach_speed, options_.gain * std::abs(p.z())) *
            (p.z() < 0.0 ? 1.0 : -1.0);
    return MakePose(Eigen::Matrix3d::Identity(), p + dt * v);
  }
  Eigen::Vector3d v = -options_.gain * (p - p_pre);
  if (v.norm() > options_.max_speed) v *= options_.max_speed / v.norm();
  const Eigen::Vector3d next = p + dt * v;
  const double progress = start_distance_ > 0.0
                              ? std::clamp(1.0 - (next - p_pre).norm() / start_distance_, 0.0, 1.0)
                              : 1.0;
  return MakePose(
      start_rotation_.slerp(progress, Eigen::Quaterniond::Identity()).toRotationMatrix(), next);
}

}  // namespace kg
