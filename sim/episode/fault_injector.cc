#include "sim/episode/fault_injector.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "runtime/common/error.h"

namespace kg {
namespace {

std::string Mm(double metres) {
  std::ostringstream s;
  s.precision(1);
  s << std::fixed << 1000.0 * metres << " mm";
  return s.str();
}

bool IsFrameFault(FaultKind k) {
  return k == FaultKind::kDroppedFrame || k == FaultKind::kNanFrame || k == FaultKind::kHalfFrame;
}

}  // namespace

bool FaultOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  const std::pair<double, double> ranges[] = {{push_distance_min, push_distance_max},
                                              {push_delay_min, push_delay_max},
                                              {slip_rise_min, slip_rise_max},
                                              {refusal_delay_min, refusal_delay_max},
                                              {refusal_duration_min, refusal_duration_max}};
  for (const auto& [lo, hi] : ranges) {
    if (!(lo >= 0.0 && lo <= hi && std::isfinite(hi)))
      return fail("fault ranges must be finite with 0 <= min <= max");
  }
  if (!(miss_clearance > 0.0) || !(slip_force >= 0.0))
    return fail("miss_clearance must be positive and slip_force not negative");
  return true;
}

FaultInjector::FaultInjector(SimWorld& world, int object, std::vector<FaultKind> faults,
                             const FaultOptions& options, unsigned seed)
    : world_(world), object_(object), planned_(std::move(faults)), options_(options), rng_(seed) {
  std::string why;
  KG_CHECK_ARG(options_.IsValid(&why), "invalid FaultOptions: ", why);
  KG_CHECK_ARG(planned_.empty() || (object_ >= 0 && object_ < world_.num_objects()),
               "fault object ", object_, " out of range [0, ", world_.num_objects(), ")");
}

bool FaultInjector::Planned(FaultKind k) const {
  return std::find(planned_.begin(), planned_.end(), k) != planned_.end() &&
         std::find(fired_.begin(), fired_.end(), k) == fired_.end();
}

void FaultInjector::Fire(FaultKind k, const std::string& what) {
  fired_.push_back(k);
  log_.push_back(std::string(ToString(k)) + ": " + what);
}

double FaultInjector::Uniform(double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng_);
}

std::vector<FaultKind> FaultInjector::fired() const {
  std::vector<FaultKind> out = fired_;
  // A refusal window fired when the arm refused at least one command.
  if (refusal_scheduled_ && world_.arm().refused_commands() > 0) {
    out.push_back(FaultKind::kCommandRefused);
  }
  return out;
}

void FaultInjector::OnFrame(PointCloud& cloud_C) {
  if (frames_++ > 0) return;
  for (const FaultKind k : planned_) {
    if (!IsFrameFault(k) || !Planned(k)) continue;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    if (k == FaultKind::kDroppedFrame) {
      cloud_C.points.resize(3, 0);
      cloud_C.normals.resize(3, 0);
      cloud_C.width = 0;
      cloud_C.height = 1;
      Fire(k, "the first frame was not delivered");
    } else if (k == FaultKind::kNanFrame) {
      cloud_C.points.setConstant(nan);
      Fire(k, "the first frame has no returns");
    } else {
      const bool upper = std::uniform_int_distribution<int>(0, 1)(rng_) == 0;
      const int rows = cloud_C.height / 2;
      const int first = upper ? 0 : cloud_C.height - rows;
      cloud_C.points
          .middleCols(static_cast<Eigen::Index>(first) * cloud_C.width,
                      static_cast<Eigen::Index>(rows) * cloud_C.width)
          .setConstant(nan);
      Fire(k, std::string("the first frame lost its ") + (upper ? "upper" : "lower") + " " +
                  std::to_string(rows) + " rows");
    }
    return;
  }
}

void FaultInjector::OnStage(const StageRecord& stage) {
  if (stage.state != EpisodeState::kSelect || stage.failed || t_reach_ >= 0.0) return;
  t_reach_ = world_.time();
  if (Planned(FaultKind::kObjectPushed)) {
    push_at_ = t_reach_ + Uniform(options_.push_delay_min, options_.push_delay_max);
  }
  if (Planned(FaultKind::kCommandRefused) && !refusal_scheduled_) {
    const double from = t_reach_ + Uniform(options_.refusal_delay_min, options_.refusal_delay_max);
    const double d = Uniform(options_.refusal_duration_min, options_.refusal_duration_max);
    world_.arm().RefuseCommands(from, from + d);
    refusal_scheduled_ = true;
    std::ostringstream s;
    s.precision(3);
    s << std::fixed << "commands refused from " << from - t_reach_ << " s into the reach for " << d
      << " s";
    log_.push_back(std::string(ToString(FaultKind::kCommandRefused)) + ": " + s.str());
  }
  if (Planned(FaultKind::kLiftSlip)) {
    slip_rise_ = Uniform(options_.slip_rise_min, options_.slip_rise_max);
  }
}

void FaultInjector::OnStep() {
  if (planned_.empty() || t_reach_ < 0.0) return;
  SimArm& arm = world_.arm();
  SimGripper& gripper = world_.gripper();
  const Pose X_WT = arm.ForwardKinematics(arm.positions());
  const bool closing = gripper.target_width() <= 1e-9;
  if (push_at_ >= 0.0 && !closing && world_.time() >= push_at_ &&
      Planned(FaultKind::kObjectPushed)) {
    const double heading = Uniform(-M_PI, M_PI);
    const double d = Uniform(options_.push_distance_min, options_.push_distance_max);
    const Eigen::Vector3d shift = d * Eigen::Vector3d(std::cos(heading), std::sin(heading), 0.0);
    world_.SetObjectPose(object_, Translation(shift) * world_.ObjectPose(object_));
    std::ostringstream s;
    s.precision(2);
    s << std::fixed << "pushed " << Mm(d) << " at heading " << heading * 180.0 / M_PI << " deg, "
      << world_.time() - t_reach_ << " s into the reach";
    Fire(FaultKind::kObjectPushed, s.str());
  }
  if (closing && !close_seen_) {
    close_seen_ = true;
    close_z_ = X_WT.translation().z();
    if (Planned(FaultKind::kClosedOnNothing)) {
      // Along the closing axis when it is horizontal enough, else across it.
      Eigen::Vector3d u = X_WT.linear().col(0);
      u.z() = 0.0;
      if (u.norm() < 0.5) {
        u = X_WT.linear().col(1);
        u.z() = 0.0;
      }
      u.normalize();
      const Pose X_WO = world_.ObjectPose(object_);
      const Eigen::Matrix3Xd& v = world_.scene().objects[object_].geometry.mesh.vertices;
      double radius = 0.0;
      for (Eigen::Index i = 0; i < v.cols(); ++i)
        radius = std::max(radius, v.col(i).head<2>().norm());
      const double d = 2.0 * radius + options_.miss_clearance;
      // Towards the point below the arm's home tool position (the middle of its reach).
      const Eigen::Vector3d p_home =
          arm.ForwardKinematics(arm.kinematics().model().home).translation();
      Eigen::Vector3d to_home = p_home - X_WO.translation();
      to_home.z() = 0.0;
      if (u.dot(to_home) < 0.0) u = -u;
      world_.SetObjectPose(object_, Translation(d * u) * X_WO);
      Fire(FaultKind::kClosedOnNothing,
           "the object was moved " + Mm(d) + " out from between the fingers as they closed");
    }
  }
  if (close_seen_ && closing && Planned(FaultKind::kLiftSlip) &&
      X_WT.translation().z() - close_z_ >= slip_rise_) {
    gripper.WeakenGrip(options_.slip_force);
    std::ostringstream s;
    s.precision(1);
    s << std::fixed << "the grip force dropped to " << options_.slip_force << " N "
      << Mm(X_WT.translation().z() - close_z_) << " up";
    Fire(FaultKind::kLiftSlip, s.str());
  }
}

}  // namespace kg
