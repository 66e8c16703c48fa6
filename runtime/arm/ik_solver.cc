#include "runtime/arm/ik_solver.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

#include "runtime/common/error.h"

namespace kg {
namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;

// Pose error of X (current) against X_target, both in B: [p_target - p;
// rotation vector of R_target R^T], the twist that moves X onto X_target.
Vector6d PoseError(const Pose& X_target, const Pose& X) {
  Vector6d e;
  e.head<3>() = X_target.translation() - X.translation();
  const Eigen::AngleAxisd aa(X_target.linear() * X.linear().transpose());
  e.tail<3>() = aa.angle() * aa.axis();
  return e;
}

constexpr double kMinDamping = 1e-10;
constexpr double kMaxDamping = 1e4;
constexpr int kMaxStalls = 8;  // accepted steps in a row that barely reduce the cost

}  // namespace

bool IkOptions::IsValid(std::string* error) const {
  auto fail = [&](const char* why) {
    if (error) *error = why;
    return false;
  };
  if (!(position_tolerance > 0.0)) return fail("position_tolerance must be positive");
  if (!(orientation_tolerance > 0.0)) return fail("orientation_tolerance must be positive");
  if (max_iterations < 1) return fail("max_iterations must be at least 1");
  if (max_restarts < 0) return fail("max_restarts must not be negative");
  if (!(initial_damping > 0.0)) return fail("initial_damping must be positive");
  if (!(orientation_weight > 0.0)) return fail("orientation_weight must be positive");
  if (!(max_step > 0.0)) return fail("max_step must be positive");
  if (!(limit_margin >= 0.0)) return fail("limit_margin must not be negative");
  return true;
}

const char* ToString(IkStatus status) {
  switch (status) {
    case IkStatus::kConverged:
      return "converged";
    case IkStatus::kOutOfWorkspace:
      return "out of workspace";
    case IkStatus::kNotConverged:
      return "not converged";
  }
  return "unknown";
}

IkSolver::IkSolver(ArmKinematics kinematics, IkOptions options)
    : kinematics_(std::move(kinematics)), options_(options) {
  std::string why;
  KG_CHECK_ARG(options_.IsValid(&why), "invalid IkOptions: ", why);
  const JointLimits& lim = kinematics_.limits();
  KG_CHECK_ARG(((lim.upper - lim.lower).array() > 2.0 * options_.limit_margin).all(),
               "limit_margin ", options_.limit_margin, " leaves no room inside the joint limits");
  lower_ = lim.lower.array() + options_.limit_margin;
  upper_ = lim.upper.array() - options_.limit_margin;
  const auto& dh = kinematics_.model().dh;
  for (int i = 1; i < kArmDof - 1; ++i) reach_ += std::hypot(dh[i].a, dh[i].d);
}

bool IkSolver::WithinWorkspace(const Pose& X_BT) const {
  const ArmModel& m = kinematics_.model();
  if (m.dh[0].a != 0.0 || m.dh[kArmDof - 1].a != 0.0) return true;
  const Pose X_BF = X_BT * m.X_FT.inverse();
  const DhRow& last = m.dh[kArmDof - 1];
  const Eigen::Vector3d z6 =
      X_BF.linear() * AxisAngle(Eigen::Vector3d::UnitX(), -last.alpha).col(2);
  const Eigen::Vector3d p_wrist = X_BF.translation() - last.d * z6;
  const Eigen::Vector3d p_shoulder(0.0, 0.0, m.dh[0].d);
  return (p_wrist - p_shoulder).norm() <= reach_ + options_.position_tolerance;
}

bool IkSolver::Descend(const Pose& X_BT, JointVector& q, IkResult& best, double& best_cost) const {
  const double w = options_.orientation_weight;
  Vector6d weight;
  weight << 1, 1, 1, w, w, w;
  double damping = options_.initial_damping;
  Vector6d e = PoseError(X_BT, kinematics_.ToolPose(q));
  double cost = e.cwiseProduct(weight).squaredNorm();
  // Keeps the lowest-cost configuration over all attempts in `best` (a
  // converged one always).
  auto record = [&] {
    const bool converged = e.head<3>().norm() <= options_.position_tolerance &&
                           e.tail<3>().norm() <= options_.orientation_tolerance;
    if (converged || cost < best_cost) {
      best_cost = cost;
      best.q = q;
      best.position_error = e.head<3>().norm();
      best.orientation_error = e.tail<3>().norm();
    }
    return converged;
  };
  int stalls = 0;
  for (int it = 0; it < options_.max_iterations; ++it) {
    if (record()) return true;
    ++best.iterations;
    const ArmJacobian J = weight.asDiagonal() * kinematics_.ToolJacobian(q);
    const Vector6d ew = e.cwiseProduct(weight);
    // Damped least squares with an active set: a joint on a limit whose step
    // points outward is frozen and the step recomputed without it.
    JointVector free = JointVector::Ones();
    JointVector dq;
    for (int pass = 0; pass <= kArmDof; ++pass) {
      const ArmJacobian Jf = J * free.asDiagonal();
      const Eigen::Matrix<double, 6, 6> A =
          Jf * Jf.transpose() + damping * Eigen::Matrix<double, 6, 6>::Identity();
      dq = Jf.transpose() * A.ldlt().solve(ew);
      bool changed = false;
      for (int i = 0; i < kArmDof; ++i) {
        if (free[i] == 0.0) continue;
        if ((q[i] <= lower_[i] && dq[i] < 0.0) || (q[i] >= upper_[i] && dq[i] > 0.0)) {
          free[i] = 0.0;
          changed = true;
        }
      }
      if (!changed) break;
    }
    const double largest = dq.cwiseAbs().maxCoeff();
    if (largest > options_.max_step) dq *= options_.max_step / largest;
    const JointVector q_new = (q + dq).cwiseMax(lower_).cwiseMin(upper_);
    const Vector6d e_new = PoseError(X_BT, kinematics_.ToolPose(q_new));
    const double cost_new = e_new.cwiseProduct(weight).squaredNorm();
    if (cost_new < cost) {
      stalls = (cost - cost_new < 1e-6 * cost) ? stalls + 1 : 0;
      q = q_new;
      e = e_new;
      cost = cost_new;
      damping = std::max(damping * 0.3, kMinDamping);
      if (stalls >= kMaxStalls) break;
    } else {
      damping *= 10.0;
      if (damping > kMaxDamping) break;
    }
  }
  return record();
}

IkResult IkSolver::Solve(const Pose& X_BT, const JointVector& q_seed, std::mt19937& rng) const {
  KG_CHECK_ARG(X_BT.matrix().allFinite(), "target pose X_BT is not finite");
  KG_CHECK_ARG(q_seed.allFinite(), "q_seed is not finite");
  IkResult result;
  JointVector q = q_seed.cwiseMax(lower_).cwiseMin(upper_);
  if (!WithinWorkspace(X_BT)) {
    result.status = IkStatus::kOutOfWorkspace;
    result.q = q;
    const Pose X = kinematics_.ToolPose(q);
    result.position_error = (X.translation() - X_BT.translation()).norm();
    result.orientation_error = RotationAngle(X.linear(), X_BT.linear());
    return result;
  }
  double best_cost = std::numeric_limits<double>::infinity();
  for (int attempt = 0; attempt <= options_.max_restarts; ++attempt) {
    if (attempt > 0) {
      for (int i = 0; i < kArmDof; ++i)
        q[i] = std::uniform_real_distribution<double>(lower_[i], upper_[i])(rng);
    }
    ++result.attempts;
    if (Descend(X_BT, q, result, best_cost)) {
      result.status = IkStatus::kConverged;
      return result;
    }
  }
  result.status = IkStatus::kNotConverged;
  return result;
}

bool IkSolver::IsReachable(const Pose& X_BT, const JointVector& q_seed, std::mt19937& rng,
                           JointVector* q_out) const {
  const IkResult r = Solve(X_BT, q_seed, rng);
  if (q_out && r.success()) *q_out = r.q;
  return r.success();
}

}  // namespace kg
