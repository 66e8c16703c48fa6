#include "sim/physics/sim_arm.h"

#include <mujoco/mujoco.h>

#include <cmath>

#include "runtime/common/error.h"
#include "sim/physics/world_mjcf.h"

namespace kg {

SimArm::SimArm(const mjModel* m, mjData* d, ArmKinematics kinematics, const Pose& X_WB)
    : m_(m), d_(d), kinematics_(std::move(kinematics)), X_WB_(X_WB) {
  for (int k = 0; k < kArmDof; ++k) {
    const int j = mj_name2id(m, mjOBJ_JOINT, ArmJointName(k + 1).c_str());
    const int a = mj_name2id(m, mjOBJ_ACTUATOR, ArmActuatorName(k + 1).c_str());
    KG_CHECK_ARG(j >= 0 && a >= 0, "the model has no joint/actuator for arm joint ", k + 1);
    qpos_[k] = m->jnt_qposadr[j];
    dof_[k] = m->jnt_dofadr[j];
    actuator_[k] = a;
  }
  command_ = positions();
}

JointVector SimArm::positions() const {
  JointVector q;
  for (int k = 0; k < kArmDof; ++k) q[k] = d_->qpos[qpos_[k]];
  return q;
}

JointVector SimArm::velocities() const {
  JointVector v;
  for (int k = 0; k < kArmDof; ++k) v[k] = d_->qvel[dof_[k]];
  return v;
}

CommandStatus SimArm::CommandPositions(const JointVector& q) {
  KG_CHECK_ARG(q.allFinite(), "joint command is not finite");
  if (d_->time >= refuse_from_ && d_->time < refuse_until_) {
    ++refused_;
    return CommandStatus::kRefused;
  }
  command_ = q.cwiseMax(limits().lower).cwiseMin(limits().upper);
  for (int k = 0; k < kArmDof; ++k) d_->ctrl[actuator_[k]] = command_[k];
  return CommandStatus::kAccepted;
}

void SimArm::RefuseCommands(double from, double until) {
  KG_CHECK_ARG(std::isfinite(from) && std::isfinite(until), "refusal window must be finite");
  refuse_from_ = from;
  refuse_until_ = until;
}

void SimArm::Reset(const JointVector& q) {
  KG_CHECK_ARG(q.allFinite(), "joint positions are not finite");
  const JointVector qc = q.cwiseMax(limits().lower).cwiseMin(limits().upper);
  for (int k = 0; k < kArmDof; ++k) {
    d_->qpos[qpos_[k]] = qc[k];
    d_->qvel[dof_[k]] = 0.0;
    d_->ctrl[actuator_[k]] = qc[k];
  }
  command_ = qc;
}

void SimArm::ApplyControl() {
  for (int k = 0; k < kArmDof; ++k) d_->qfrc_applied[dof_[k]] = d_->qfrc_bias[dof_[k]];
}

}  // namespace kg
