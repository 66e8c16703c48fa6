#pragma once
// Forward kinematics and the Jacobian of an ArmModel, computed with orocos
// KDL (a KDL::Chain built from the DH table plus the tool offset).

#include <Eigen/Core>
#include <array>
#include <memory>

#include "runtime/arm/arm_model.h"

namespace kg {

using ArmJacobian = Eigen::Matrix<double, 6, kArmDof>;

class ArmKinematics {
 public:
  // Throws kg::ArgumentError when `model` is not valid (ArmModel::IsValid).
  explicit ArmKinematics(ArmModel model);
  ArmKinematics(const ArmKinematics& other);
  ArmKinematics& operator=(const ArmKinematics& other);
  ArmKinematics(ArmKinematics&&) noexcept;
  ArmKinematics& operator=(ArmKinematics&&) noexcept;
  ~ArmKinematics();

  const ArmModel& model() const { return model_; }
  const JointLimits& limits() const { return model_.limits; }

  // X_BT: the tool frame in the arm base for joint positions q (rad).
  Pose ToolPose(const JointVector& q) const;
  // X_BF: the flange in the arm base.
  Pose FlangePose(const JointVector& q) const;
  // X_B0..X_B7: DH frames 0 (base) to 7 (flange) in the base.
  std::array<Pose, kArmDof + 1> LinkFrames(const JointVector& q) const;
  // (6 x 7) geometric Jacobian of the tool frame: rows 0-2 the linear
  // velocity of the tool origin (m/s per rad/s), rows 3-5 the angular
  // velocity (rad/s per rad/s), both in the base frame B.
  ArmJacobian ToolJacobian(const JointVector& q) const;

  // True when every q_i lies within [lower_i, upper_i].
  bool WithinLimits(const JointVector& q) const;

  // Not thread-safe: the KDL solvers keep scratch state. Use one instance per
  // thread (copies are independent).
 private:
  struct Kdl;
  ArmModel model_;
  std::unique_ptr<Kdl> kdl_;
};

}  // namespace kg
