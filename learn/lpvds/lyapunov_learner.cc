#include "learn/lpvds/lyapunov_learner.h"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <nlopt.hpp>
#include <vector>

#include "runtime/common/error.h"

namespace kg {

bool LyapunovOptions::IsValid(std::string* error) const {
  std::string why;
  if (!(reward_weight >= 0 && reward_weight < 1))
    why = "reward_weight must be in [0, 1)";
  else if (!(min_eigenvalue_fraction > 0 && min_eigenvalue_fraction < 1))
    why = "min_eigenvalue_fraction must be in (0, 1)";
  else if (max_evaluations < 1)
    why = "max_evaluations must be >= 1";
  else if (!(min_speed_fraction >= 0 && min_speed_fraction < 1))
    why = "min_speed_fraction must be in [0, 1)";
  if (error) *error = why;
  return why.empty();
}

namespace {

int NumParameters(int D) { return D * (D + 1) / 2; }

Eigen::MatrixXd LowerFactor(int D, const double* theta) {
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(D, D);
  for (int i = 0; i < D; ++i) {
    for (int j = 0; j <= i; ++j) R(i, j) = i == j ? std::exp(*theta++) : *theta++;
  }
  return R;
}

// Unit position and velocity directions of the samples that move, away from x*.
void Directions(const Eigen::MatrixXd& X, const Eigen::MatrixXd& Xdot, double min_speed_fraction,
                Eigen::MatrixXd* U, Eigen::MatrixXd* W) {
  const int N = static_cast<int>(X.cols());
  const double rms_speed = std::sqrt(Xdot.squaredNorm() / std::max(N, 1));
  const double rms_dist = std::sqrt(X.squaredNorm() / std::max(N, 1));
  std::vector<int> keep;
  for (int n = 0; n < N; ++n) {
    const double s = Xdot.col(n).norm();
    const double d = X.col(n).norm();
    if (s > min_speed_fraction * rms_speed && s > 0 && d > 1e-9 * rms_dist && d > 0)
      keep.push_back(n);
  }
  U->resize(X.rows(), static_cast<int>(keep.size()));
  W->resize(X.rows(), static_cast<int>(keep.size()));
  for (size_t i = 0; i < keep.size(); ++i) {
    U->col(static_cast<int>(i)) = X.col(keep[i]).normalized();
    W->col(static_cast<int>(i)) = Xdot.col(keep[i]).normalized();
  }
}

double Cost(const Eigen::MatrixXd& U, const Eigen::MatrixXd& W, const LyapunovOptions& options,
            const double* theta, double* grad) {
  const int D = static_cast<int>(U.rows());
  const int N = static_cast<int>(U.cols());
  const double delta = options.min_eigenvalue_fraction / D;
  const double c = 1.0 - D * delta;
  const Eigen::MatrixXd R = LowerFactor(D, theta);
  const Eigen::MatrixXd S = R * R.transpose();
  const double t = S.trace();
  const Eigen::MatrixXd P = c * S / t + delta * Eigen::MatrixXd::Identity(D, D);
  const double w = options.reward_weight;
  double J = 0;
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(D, D);  // dJ/dP, P taken as a full matrix
  for (int n = 0; n < N; ++n) {
    const double psi = U.col(n).dot(P * W.col(n));
    J += psi > 0 ? psi * psi : -w * psi * psi;
    if (grad) G.noalias() += ((psi > 0 ? 2.0 : -2.0 * w) * psi) * U.col(n) * W.col(n).transpose();
  }
  const double inv_n = 1.0 / std::max(N, 1);
  if (grad) {
    G *= inv_n;
    // P = c S / t + delta I: dJ/dS = c / t (G - <G, S> / t I); S = R R^T.
    Eigen::MatrixXd H = (c / t) * G;
    H.diagonal().array() -= (c / (t * t)) * (G.array() * S.array()).sum();
    const Eigen::MatrixXd dR = (H + H.transpose()) * R;
    double* out = grad;
    for (int i = 0; i < D; ++i) {
      for (int j = 0; j <= i; ++j) *out++ = i == j ? dR(i, i) * R(i, i) : dR(i, j);
    }
  }
  return J * inv_n;
}

struct CostData {
  const Eigen::MatrixXd* U;
  const Eigen::MatrixXd* W;
  const LyapunovOptions* options;
  int evaluations = 0;
};

double NloptCost(unsigned, const double* x, double* grad, void* data) {
  auto* d = static_cast<CostData*>(data);
  ++d->evaluations;
  const double J = Cost(*d->U, *d->W, *d->options, x, grad);
  return std::isfinite(J) ? J : std::numeric_limits<double>::max();
}

double AscendingFraction(const Eigen::MatrixXd& U, const Eigen::MatrixXd& W,
                         const Eigen::MatrixXd& P) {
  int n = 0;
  for (int i = 0; i < U.cols(); ++i) n += U.col(i).dot(P * W.col(i)) > 0;
  return U.cols() > 0 ? static_cast<double>(n) / static_cast<double>(U.cols()) : 0.0;
}

void CheckData(const Eigen::MatrixXd& X, const Eigen::MatrixXd& Xdot,
               const LyapunovOptions& options) {
  std::string error;
  KG_CHECK_ARG(options.IsValid(&error), "options: ", error);
  KG_CHECK_ARG(X.rows() >= 1 && X.rows() <= 6, "dimension ", X.rows(), " outside [1, 6]");
  KG_CHECK_ARG(Xdot.rows() == X.rows() && Xdot.cols() == X.cols(), "X and Xdot must both be ",
               X.rows(), " x N");
  KG_CHECK_ARG(X.allFinite() && Xdot.allFinite(), "data must be finite");
}

}  // namespace

double LyapunovCost(const Eigen::MatrixXd& X, const Eigen::MatrixXd& Xdot,
                    const LyapunovOptions& options, const double* theta, double* grad) {
  CheckData(X, Xdot, options);
  Eigen::MatrixXd U, W;
  Directions(X, Xdot, options.min_speed_fraction, &U, &W);
  return Cost(U, W, options, theta, grad);
}

Eigen::MatrixXd LyapunovFromParameters(int dim, const LyapunovOptions& options,
                                       const double* theta) {
  KG_CHECK_ARG(dim >= 1 && dim <= 6, "dimension ", dim, " outside [1, 6]");
  const double delta = options.min_eigenvalue_fraction / dim;
  const Eigen::MatrixXd R = LowerFactor(dim, theta);
  const Eigen::MatrixXd S = R * R.transpose();
  return (1.0 - dim * delta) * S / S.trace() + delta * Eigen::MatrixXd::Identity(dim, dim);
}

LyapunovResult LearnLyapunovMatrix(const Eigen::MatrixXd& X, const Eigen::MatrixXd& Xdot,
                                   const LyapunovOptions& options) {
  CheckData(X, Xdot, options);
  const int D = static_cast<int>(X.rows());
  Eigen::MatrixXd U, W;
  Directions(X, Xdot, options.min_speed_fraction, &U, &W);
  KG_CHECK_ARG(U.cols() > 0, "no sample moves away from the attractor: no Lyapunov matrix to fit");
  LyapunovResult r;
  r.samples = static_cast<int>(U.cols());
  std::vector<double> theta(NumParameters(D), 0.0);  // R = I: P = I / D
  r.cost_identity = Cost(U, W, options, theta.data(), nullptr);
  r.ascending_identity = AscendingFraction(U, W, Eigen::MatrixXd::Identity(D, D));
  if (D > 1) {
    nlopt::opt opt(nlopt::LD_LBFGS, static_cast<unsigned>(theta.size()));
    CostData data{&U, &W, &options};
    opt.set_min_objective(NloptCost, &data);
    opt.set_maxeval(options.max_evaluations);
    opt.set_ftol_rel(1e-10);
    double f = 0;
    const std::vector<double> start = theta;
    try {
      opt.optimize(theta, f);
    } catch (const std::runtime_error&) {
      // NLopt's roundoff/failure endings: the cost below decides what is kept.
    }
    if (!(Cost(U, W, options, theta.data(), nullptr) <= r.cost_identity)) theta = start;
    r.evaluations = data.evaluations;
  }
  Eigen::MatrixXd P = LyapunovFromParameters(D, options, theta.data());
  P = 0.5 * (P + P.transpose());
  r.cost = Cost(U, W, options, theta.data(), nullptr);
  r.ascending = AscendingFraction(U, W, P);
  const double lmax = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(P, Eigen::EigenvaluesOnly)
                          .eigenvalues()(D - 1);
  r.P = P / lmax;
  return r;
}

}  // namespace kg
