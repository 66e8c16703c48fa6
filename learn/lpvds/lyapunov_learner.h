#pragma once
// The Lyapunov matrix of an LPV-DS, estimated from the demonstrations before
// the dynamics (the P-QLF step of Figueroa & Billard 2018, ds-opt): the
// quadratic V(x) = (x - x*)^T P (x - x*) that the demonstrated velocities
// descend as far as they can. Real reaching motions often move away from the
// attractor in the Euclidean sense for a while (a lift before the reach);
// SEDS's V = |x - x*|^2 forbids that, a learned P can allow it.
//   psi_n = (x_n - x*)^T P xdot_n / (|x_n - x*| |xdot_n|)   (cosine-like, in [-1, 1])
//   J(P)  = 1/N sum_n [ max(psi_n, 0)^2 - w min(psi_n, 0)^2 ]
// (Khansari-Zadeh & Billard's weighted asymmetric cost: ascending samples
// are penalised, descending ones rewarded with weight w). ds-opt uses
// w = 1e-4; the default here is 0: on demonstrations that already descend
// |x - x*| almost everywhere the reward alone drives P to the eigenvalue
// floor (measured on the KUKA reach demos: eigenvalues 0.036, 0.036, 1 and
// twice the ascending samples of P = I), while with w = 0 P moves away from
// the identity only as far as ascending samples demand. P is
// parametrised as P = (1 - D delta) R R^T / tr(R R^T) + delta I with R lower
// triangular (log diagonal), so trace(P) = 1 and every eigenvalue of P is at
// least delta = min_eigenvalue_fraction / D; L-BFGS with the analytic
// gradient, from P = I / D. The result is scaled so its largest eigenvalue
// is 1.

#include <Eigen/Core>
#include <string>

namespace kg {

struct LyapunovOptions {
  double reward_weight = 0;              // w (ds-opt: 1e-4)
  double min_eigenvalue_fraction = 0.1;  // D delta: every eigenvalue >= this / D of trace(P)
  int max_evaluations = 500;             // L-BFGS objective + gradient evaluations
  double min_speed_fraction = 1e-3;      // samples slower than this x the RMS speed are skipped

  bool IsValid(std::string* error) const;
};

struct LyapunovResult {
  Eigen::MatrixXd P;              // (D x D) symmetric positive definite, largest eigenvalue 1
  double cost_identity = 0;       // J at P = I / D
  double cost = 0;                // J at the result
  double ascending_identity = 0;  // fraction of samples with (x - x*)^T xdot > 0
  double ascending = 0;           // fraction with (x - x*)^T P xdot > 0
  int samples = 0;                // samples used
  int evaluations = 0;
};

// The cost J and, if grad is not null, its gradient at theta (D(D+1)/2
// values: R's lower triangle row by row, diagonal entries as logs).
// X, Xdot: (D x N) positions with x* = 0 and velocities.
double LyapunovCost(const Eigen::MatrixXd& X, const Eigen::MatrixXd& Xdot,
                    const LyapunovOptions& options, const double* theta, double* grad);

// P from theta (the parametrisation above, trace 1).
Eigen::MatrixXd LyapunovFromParameters(int dim, const LyapunovOptions& options,
                                       const double* theta);

// X, Xdot: (D x N) positions in the target frame (x* = 0) and velocities.
// Throws kg::ArgumentError for bad options, mismatched sizes, non-finite data
// or no moving sample away from x*.
LyapunovResult LearnLyapunovMatrix(const Eigen::MatrixXd& X, const Eigen::MatrixXd& Xdot,
                                   const LyapunovOptions& options);

}  // namespace kg
