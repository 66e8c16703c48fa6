#include "runtime/dynamics/cds_controller.h"

#include <algorithm>
#include <cmath>

#include "runtime/common/error.h"

namespace kg {

bool CdsControllerOptions::IsValid(std::string* error) const {
  auto fail = [&](const char* what) {
    if (error) *error = what;
    return false;
  };
  if (!(alpha >= 0) || !std::isfinite(alpha)) return fail("alpha must be >= 0 (0: the model's)");
  if (!(beta >= 0) || !std::isfinite(beta)) return fail("beta must be >= 0 (0: the model's)");
  if (!(dt > 0) || !std::isfinite(dt)) return fail("dt must be > 0");
  if (!(align_distance > 0)) return fail("align_distance must be > 0");
  return true;
}

bool CdsRolloutOptions::IsValid(std::string* error) const {
  auto fail = [&](const char* what) {
    if (error) *error = what;
    return false;
  };
  if (!(tolerance > 0)) return fail("tolerance must be > 0");
  if (!(max_time > 0)) return fail("max_time must be > 0");
  if (record_every < 1) return fail("record_every must be >= 1");
  for (const CdsPush& p : pushes) {
    if (!(p.time >= 0) || !p.offset.allFinite())
      return fail("a push needs time >= 0, finite offset");
  }
  return true;
}

CdsController::CdsController(CdsModel model, const CdsControllerOptions& options)
    : model_(std::move(model)), options_(options), master_(model_.master), slave_(model_.slave) {
  std::string error;
  KG_CHECK_ARG(IsValid(model_, &error), error);
  KG_CHECK_ARG(options.IsValid(&error), error);
  const GaussianMixture& g = model_.inference;
  const int K = g.num_components();
  KG_CHECK_ARG(K <= kMaxDsComponents, "inference has ", K, " components, at most ",
               kMaxDsComponents);
  alpha_ = options.alpha > 0 ? options.alpha : model_.alpha;
  beta_ = options.beta > 0 ? options.beta : model_.beta;
  log_w_.resize(K);
  mean_psi_.resize(K);
  inv_var_.resize(K);
  offset_.resize(K);
  slope_.resize(K);
  for (int k = 0; k < K; ++k) {
    const double srr = g.covariances[k](0, 0);
    log_w_(k) = std::log(g.priors(k)) - 0.5 * std::log(srr);
    mean_psi_(k) = g.means(0, k);
    inv_var_(k) = 1.0 / srr;
    slope_(k) = g.covariances[k](1, 0) / srr;
    offset_(k) = g.means(1, k) - slope_(k) * g.means(0, k);
  }
  at_zero_ = Conditional(0.0);
}

double CdsController::Conditional(double psi) const {
  const int K = static_cast<int>(log_w_.size());
  double lw[kMaxDsComponents];
  double max_log = -INFINITY;
  for (int k = 0; k < K; ++k) {
    const double d = psi - mean_psi_(k);
    lw[k] = log_w_(k) - 0.5 * d * d * inv_var_(k);
    max_log = std::max(max_log, lw[k]);
  }
  double sum = 0, acc = 0;
  for (int k = 0; k < K; ++k) {
    const double w = std::exp(lw[k] - max_log);
    sum += w;
    acc += w * (offset_(k) + slope_(k) * psi);
  }
  return acc / sum;
}

double CdsController::CoupledApproach(double psi) const { return Conditional(psi) - at_zero_; }

CdsReach CdsController::Begin(const Eigen::Vector3d& p_GE0, const Eigen::Quaterniond& q_GE0) const {
  KG_CHECK_ARG(p_GE0.allFinite(), "start position must be finite");
  CdsReach reach;
  reach.start_distance = p_GE0.norm();
  reach.q_GE0 = q_GE0.normalized();
  return reach;
}

CdsCommand CdsController::Step(const CdsReach& reach, const Eigen::Vector3d& p_GE) const {
  const double dt = options_.dt;
  CdsCommand c;
  double xi_t[2] = {p_GE.x(), p_GE.y()};
  double xidot_t[2];
  master_.Velocity(xi_t, xidot_t);
  const double x_next = xi_t[0] + xidot_t[0] * dt;
  const double y_next = xi_t[1] + xidot_t[1] * dt;
  const double target_a = CoupledApproach(std::hypot(x_next, y_next));
  const double s = beta_ * (p_GE.z() - target_a);
  double f_a = 0;
  slave_.Velocity(&s, &f_a);
  const double xidot_a = alpha_ * f_a;
  c.v_GE = Eigen::Vector3d(xidot_t[0], xidot_t[1], xidot_a);
  c.p_GE_next = Eigen::Vector3d(x_next, y_next, p_GE.z() + xidot_a * dt);
  const double d = p_GE.norm();
  const double span = reach.start_distance - options_.align_distance;
  c.progress = span > 0 ? std::clamp((reach.start_distance - d) / span, 0.0, 1.0) : 1.0;
  c.q_GE = reach.q_GE0.slerp(c.progress, Eigen::Quaterniond::Identity());
  return c;
}

CdsRollout RolloutCds(const CdsController& controller, const Eigen::Vector3d& p_GE0,
                      const Eigen::Quaterniond& q_GE0, const CdsRolloutOptions& options,
                      double approach_distance) {
  std::string error;
  KG_CHECK_ARG(options.IsValid(&error), error);
  const double dt = controller.dt();
  const CdsReach reach = controller.Begin(p_GE0, q_GE0);
  std::vector<Eigen::Vector3d> pos;
  std::vector<Eigen::Quaterniond> rot;
  std::vector<double> times;
  std::vector<bool> pushed(options.pushes.size(), false);
  CdsRollout r;
  Eigen::Vector3d p = p_GE0;
  const int max_steps = static_cast<int>(std::ceil(options.max_time / dt));
  int step = 0;
  for (;; ++step) {
    const double t = step * dt;
    for (std::size_t i = 0; i < options.pushes.size(); ++i) {
      if (!pushed[i] && t >= options.pushes[i].time) {
        p += options.pushes[i].offset;
        pushed[i] = true;
      }
    }
    const CdsCommand c = controller.Step(reach, p);
    const bool done = p.norm() < options.tolerance || step == max_steps;
    if (step % options.record_every == 0 || done) {
      pos.push_back(p);
      rot.push_back(c.q_GE);
      times.push_back(t);
    }
    if (done) break;
    const Eigen::Vector3d move = c.p_GE_next - p;
    if (p.norm() > approach_distance) {
      r.max_approach_angle_deg = 0;  // not yet in the final approach
    } else if (move.norm() > 0) {
      const double cos_a = std::clamp(move.z() / move.norm(), -1.0, 1.0);
      r.max_approach_angle_deg = std::max(r.max_approach_angle_deg, std::acos(cos_a) * 180 / M_PI);
    }
    p = c.p_GE_next;
  }
  const int n = static_cast<int>(pos.size());
  r.positions.resize(3, n);
  r.orientations.resize(4, n);
  r.times.resize(n);
  for (int i = 0; i < n; ++i) {
    r.positions.col(i) = pos[i];
    r.orientations.col(i) << rot[i].w(), rot[i].x(), rot[i].y(), rot[i].z();
    r.times(i) = times[i];
  }
  r.steps = step;
  r.duration = step * dt;
  r.final_distance = p.norm();
  r.converged = p.norm() < options.tolerance;
  return r;
}

}  // namespace kg
