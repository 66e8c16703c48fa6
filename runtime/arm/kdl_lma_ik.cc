#include "runtime/arm/kdl_lma_ik.h"

#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/jntarray.hpp>

#include "runtime/arm/kdl_conversions.h"

namespace kg {

struct KdlLmaIk::Kdl {
  explicit Kdl(const ArmModel& m)
      : chain(MakeKdlChain(m)), solver(chain), q_in(kArmDof), q_out(kArmDof) {}
  KDL::Chain chain;
  KDL::ChainIkSolverPos_LMA solver;
  KDL::JntArray q_in;
  KDL::JntArray q_out;
};

KdlLmaIk::KdlLmaIk(const ArmModel& model) : kdl_(std::make_unique<Kdl>(model)) {}
KdlLmaIk::~KdlLmaIk() = default;

bool KdlLmaIk::Solve(const Pose& X_BT, const JointVector& q_seed, JointVector& q_out) {
  kdl_->q_in.data = q_seed;
  const int rc = kdl_->solver.CartToJnt(kdl_->q_in, ToKdlFrame(X_BT), kdl_->q_out);
  q_out = kdl_->q_out.data;
  return rc == KDL::SolverI::E_NOERROR;
}

}  // namespace kg
