#include "runtime/pipeline/cds_reach_generator.h"

#include "runtime/common/error.h"
#include "runtime/pipeline/object_model.h"

namespace kg {

bool CdsReachOptions::IsValid(std::string* error) const {
  if (max_speed > 0.0 && align_distance > 0.0 && dt > 0.0) return true;
  if (error) *error = "max_speed, align_distance and dt must be positive";
  return false;
}

CdsReachGenerator::CdsReachGenerator(CdsReachOptions options) : options_(options) {
  std::string why;
  KG_CHECK_ARG(options_.IsValid(&why), "invalid CdsReachOptions: ", why);
}

void CdsReachGenerator::Start(const ObjectModel& object, const Pose& X_GT, double standoff) {
  KG_CHECK_ARG(standoff >= 0.0, "standoff must not be negative");
  CdsControllerOptions o;
  o.dt = options_.dt;
  o.align_distance = options_.align_distance;
  controller_.emplace(*object.cds, o);
  reach_ = controller_->Begin(X_GT.translation(), Eigen::Quaterniond(X_GT.linear()));
}

Pose CdsReachGenerator::Next(const Pose& X_GT, double dt) {
  KG_CHECK_ARG(controller_.has_value(), "Next() before Start()");
  const CdsCommand c = controller_->Step(reach_, X_GT.translation());
  Eigen::Vector3d v_GT = c.v_GE;
  const double speed = v_GT.norm();
  if (speed > options_.max_speed) v_GT *= options_.max_speed / speed;
  return MakePose(c.q_GE.toRotationMatrix(), X_GT.translation() + dt * v_GT);
}

}  // namespace kg
