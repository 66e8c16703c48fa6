#include "sim/physics/sim_gripper.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>

#include "runtime/common/error.h"
#include "sim/physics/world_mjcf.h"

namespace kg {
namespace {
constexpr double kStoppedSpeed = 0.005;  // m/s
constexpr double kBlockedShort =
    0.0005;  // m: a width this close to its target has nothing between the
             // fingers; twice this short, a stopped finger is blocked
constexpr double kShortOfTarget = 0.001;  // m the width of a holding gripper is short of its target
constexpr double kClosedWidth = 0.001;    // m
constexpr double kRateTimeConstant = 0.05;  // s, low-pass filter of the width rate (contacts buzz)
constexpr double kWindup = 1.5;             // reference lead, in travels of saturated force
}  // namespace

SimGripper::SimGripper(const mjModel* m, mjData* d, const Wsg50Geometry& geometry,
                       SimGripperGains gains)
    : m_(m),
      d_(d),
      geometry_(geometry),
      gains_(gains),
      target_width_(geometry.max_opening),
      force_limit_(geometry.max_force) {
  for (const Finger f : {Finger::kA, Finger::kB}) {
    const int i = static_cast<int>(f);
    const int j = mj_name2id(m, mjOBJ_JOINT, FingerJointName(f).c_str());
    const int a = mj_name2id(m, mjOBJ_ACTUATOR, FingerActuatorName(f).c_str());
    KG_CHECK_ARG(j >= 0 && a >= 0, "the model has no joint/motor for finger ", FingerJointName(f));
    qpos_[i] = m->jnt_qposadr[j];
    dof_[i] = m->jnt_dofadr[j];
    actuator_[i] = a;
  }
}

void SimGripper::Move(double width, double force_limit) {
  KG_CHECK_ARG(width >= 0.0 && width <= geometry_.max_opening, "width must be in [0, ",
               geometry_.max_opening, "] m, got ", width);
  KG_CHECK_ARG(force_limit > 0.0 && force_limit <= geometry_.max_force,
               "force_limit must be in (0, ", geometry_.max_force, "] N, got ", force_limit);
  target_width_ = width;
  force_limit_ = force_limit;
  force_cap_ = -1.0;
  pressing_[0] = pressing_[1] = false;
}

double SimGripper::force() const { return std::max(std::abs(force_[0]), std::abs(force_[1])); }

void SimGripper::WeakenGrip(double force_cap) {
  KG_CHECK_ARG(force_cap >= 0.0, "force_cap must not be negative, got ", force_cap);
  force_cap_ = force_cap;
}

double SimGripper::travel(Finger f) const { return d_->qpos[qpos_[static_cast<int>(f)]]; }
double SimGripper::travel_rate(Finger f) const { return d_->qvel[dof_[static_cast<int>(f)]]; }

double SimGripper::width() const {
  return geometry_.max_opening - travel(Finger::kA) - travel(Finger::kB);
}

bool SimGripper::holding() const {
  // The fingers move independently, so the pair may drift sideways with the
  // object (a hanging plate swings): what matters is the width, as the WSG 50
  // measures it, and the grip force.
  const bool pressed = (pressing_[0] && std::abs(force_[0]) >= 0.99 * force_limit_) ||
                       (pressing_[1] && std::abs(force_[1]) >= 0.99 * force_limit_);
  const double w = width();
  return pressed && std::abs(width_rate_) < kStoppedSpeed && w > kClosedWidth &&
         std::abs(w - target_width_) > kShortOfTarget;
}

void SimGripper::Reset(double width) {
  KG_CHECK_ARG(width >= 0.0 && width <= geometry_.max_opening, "width must be in [0, ",
               geometry_.max_opening, "] m, got ", width);
  for (int i = 0; i < 2; ++i) {
    d_->qpos[qpos_[i]] = 0.5 * (geometry_.max_opening - width);
    d_->qvel[dof_[i]] = 0.0;
    reference_[i] = d_->qpos[qpos_[i]];
    pressing_[i] = false;
  }
  width_rate_ = 0.0;
  target_width_ = width;
}

void SimGripper::ApplyControl() {
  const double target_travel = 0.5 * (geometry_.max_opening - target_width_);
  const double max_change = gains_.speed * m_->opt.timestep;
  const double limit = force_cap_ >= 0.0 ? std::min(force_limit_, force_cap_) : force_limit_;
  const double lead = kWindup * force_limit_ / gains_.kp;
  // > 0: the width is short of its target while closing (< 0 while opening).
  const double width_short = width() - target_width_;
  const double rate = -(travel_rate(Finger::kA) + travel_rate(Finger::kB));
  width_rate_ += std::min(1.0, m_->opt.timestep / kRateTimeConstant) * (rate - width_rate_);
  if (std::abs(width_short) <= kBlockedShort)
    pressing_[0] = pressing_[1] = false;  // nothing in between
  for (int i = 0; i < 2; ++i) {
    const double q = d_->qpos[qpos_[i]];
    const bool finger_short = (target_travel - q) * std::copysign(1.0, width_short) > kBlockedShort;
    // The reference can go no further: at the target, or as far ahead as the anti-windup allows.
    const bool reference_done = std::abs(reference_[i] - target_travel) < 1e-12 ||
                                std::abs(reference_[i] - q) >= lead - 1e-9;
    if (!pressing_[i] && reference_done && finger_short &&
        std::abs(d_->qvel[dof_[i]]) < kStoppedSpeed &&
        std::abs(width_short) > 2.0 * kBlockedShort) {
      pressing_[i] = true;
    }
    if (pressing_[i]) {
      reference_[i] = q + std::copysign(lead, width_short);
    } else {
      reference_[i] += std::clamp(target_travel - reference_[i], -max_change, max_change);
    }
    // Anti-windup: a blocked finger's reference stays just beyond the travel
    // at which the force saturates, so it reopens at once.
    reference_[i] = std::clamp(reference_[i], q - lead, q + lead);
    // A pressing finger pushes with the force limit, damped (so that two
    // pressing fingers and the object between them do not drift freely).
    const double f = pressing_[i]
                         ? std::copysign(limit, width_short) - gains_.kd * d_->qvel[dof_[i]]
                         : gains_.kp * (reference_[i] - q) - gains_.kd * d_->qvel[dof_[i]];
    force_[i] = std::clamp(f, -limit, limit);
    d_->ctrl[actuator_[i]] = force_[i];
    d_->qfrc_applied[dof_[i]] = d_->qfrc_bias[dof_[i]];
  }
}

}  // namespace kg
