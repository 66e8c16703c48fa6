#include "runtime/arm/arm_kinematics.h"

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/frames.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>
#include <string>

#include "runtime/arm/kdl_conversions.h"
#include "runtime/common/error.h"

namespace kg {

struct ArmKinematics::Kdl {
  explicit Kdl(const ArmModel& m)
      : chain(MakeKdlChain(m)), fk(chain), jac_solver(chain), q(kArmDof), jac(kArmDof) {}
  KDL::Chain chain;  // 7 DH segments, then a fixed tool segment
  KDL::ChainFkSolverPos_recursive fk;
  KDL::ChainJntToJacSolver jac_solver;
  KDL::JntArray q;
  KDL::Jacobian jac;
  KDL::Frame frame;
};

ArmKinematics::ArmKinematics(ArmModel model) : model_(std::move(model)) {
  std::string why;
  KG_CHECK_ARG(model_.IsValid(&why), "invalid arm model '", model_.name, "': ", why);
  kdl_ = std::make_unique<Kdl>(model_);
}

ArmKinematics::ArmKinematics(const ArmKinematics& other)
    : model_(other.model_), kdl_(std::make_unique<Kdl>(other.model_)) {}

ArmKinematics& ArmKinematics::operator=(const ArmKinematics& other) {
  if (this != &other) {
    model_ = other.model_;
    kdl_ = std::make_unique<Kdl>(model_);
  }
  return *this;
}

ArmKinematics::ArmKinematics(ArmKinematics&&) noexcept = default;
ArmKinematics& ArmKinematics::operator=(ArmKinematics&&) noexcept = default;
ArmKinematics::~ArmKinematics() = default;

Pose ArmKinematics::ToolPose(const JointVector& q) const {
  kdl_->q.data = q;
  kdl_->fk.JntToCart(kdl_->q, kdl_->frame);
  return ToPose(kdl_->frame);
}

Pose ArmKinematics::FlangePose(const JointVector& q) const {
  kdl_->q.data = q;
  kdl_->fk.JntToCart(kdl_->q, kdl_->frame, kArmDof);
  return ToPose(kdl_->frame);
}

std::array<Pose, kArmDof + 1> ArmKinematics::LinkFrames(const JointVector& q) const {
  std::array<Pose, kArmDof + 1> frames;
  frames[0] = Pose::Identity();
  kdl_->q.data = q;
  for (int i = 1; i <= kArmDof; ++i) {
    kdl_->fk.JntToCart(kdl_->q, kdl_->frame, i);
    frames[i] = ToPose(kdl_->frame);
  }
  return frames;
}

ArmJacobian ArmKinematics::ToolJacobian(const JointVector& q) const {
  kdl_->q.data = q;
  kdl_->jac_solver.JntToJac(kdl_->q, kdl_->jac);
  return kdl_->jac.data;
}

bool ArmKinematics::WithinLimits(const JointVector& q) const {
  return (q.array() >= model_.limits.lower.array()).all() &&
         (q.array() <= model_.limits.upper.array()).all();
}

}  // namespace kg
