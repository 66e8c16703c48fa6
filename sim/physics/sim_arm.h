#pragma once
// The simulated KUKA LWR 4 of a SimWorld: implements kg::Arm on the shared
// mjModel/mjData. Joint position commands go to MuJoCo position actuators
// (the joint-impedance servo); gravity and Coriolis forces of the arm and
// gripper are compensated exactly (qfrc_applied = qfrc_bias before each
// step, as MuJoCo 2.2.2 has no gravcomp attribute).

#include "runtime/arm/arm_kinematics.h"
#include "runtime/hardware/arm.h"

struct mjModel_;
struct mjData_;

namespace kg {

class SimArm : public Arm {
 public:
  // Binds to the joints and actuators WorldMjcf generated. Throws
  // kg::ArgumentError when an element is missing.
  SimArm(const mjModel_* m, mjData_* d, ArmKinematics kinematics, const Pose& X_WB);

  const JointLimits& limits() const override { return kinematics_.limits(); }
  JointVector positions() const override;
  JointVector velocities() const override;
  // Commands joint positions (rad), clamped into the limits; refused (the
  // command is dropped) while simulated time is inside a window set by
  // RefuseCommands. Throws kg::ArgumentError for non-finite values.
  CommandStatus CommandPositions(const JointVector& q) override;
  Pose ForwardKinematics(const JointVector& q) const override {
    return X_WB_ * kinematics_.ToolPose(q);
  }

  // The last commanded positions (rad).
  const JointVector& commanded() const { return command_; }
  const ArmKinematics& kinematics() const { return kinematics_; }
  // X_WB: the arm base in the world.
  const Pose& base_pose() const { return X_WB_; }

  // Fault injection: commands sent while the simulated time t satisfies
  // from <= t < until are refused (one window; a new call replaces it).
  void RefuseCommands(double from, double until);
  // Commands refused so far.
  int refused_commands() const { return refused_; }

  // Places the joints at q with zero velocity and commands q (no dynamics:
  // call SimWorld::Forward afterwards).
  void Reset(const JointVector& q);
  // Called by SimWorld between mj_step1 and mj_step2.
  void ApplyControl();

 private:
  const mjModel_* m_;
  mjData_* d_;
  ArmKinematics kinematics_;
  Pose X_WB_;
  int qpos_[kArmDof];
  int dof_[kArmDof];
  int actuator_[kArmDof];
  JointVector command_;
  double refuse_from_ = 0.0;
  double refuse_until_ = 0.0;
  int refused_ = 0;
};

}  // namespace kg
