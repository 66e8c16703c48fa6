#pragma once
// A SEDS objective and its analytic gradient over the unconstrained
// parametrisation of seds_parameters.h, on data in the target frame (x* = 0).
//   MSE:         J = 1/N sum_n 1/2 w_n |f(x_n) - xdot_n|^2 (w_n = 1 unless given),
//                f(x) = sum_k h_k(x) A_k x, h_k the gating posteriors,
//                A_k = P^-1 S_k with S_k the stable matrix of the
//                parametrisation and P a fixed Lyapunov matrix (I for SEDS,
//                learned for LPV-DS), so A_k^T P + P A_k = S_k + S_k^T < 0;
//   likelihood:  J = -1/N sum_n log sum_k pi_k N(x_n; mu_k, S_k)
//                                     N(xdot_n; A_k x_n, M_k M_k^T),
//                the joint (x, xdot) mixture with mean A_k mu_k and
//                cross-covariance A_k S_k forced by SEDS.
// With a fixed gating the Gaussian log-densities of every point are computed
// once at construction. The point loop is compiled for each dimension 1..6
// and allocates nothing: every buffer is sized at construction.

#include <Eigen/Core>
#include <memory>

#include "learn/seds/seds_parameters.h"

namespace kg {

class SedsObjectiveFunction {
 public:
  // X, Xdot: (D x N) positions (target frame) and velocities, D = layout.dim.
  // eps > 0: the stability margin of the parametrisation. When
  // layout.optimize_gating is false, `gating` supplies the fixed means and L.
  // lyapunov: (D x D) symmetric positive definite P, or empty for P = I.
  // weights: (N) w_n >= 0 of the MSE objective, or empty for w_n = 1.
  SedsObjectiveFunction(const Eigen::MatrixXd& X, const Eigen::MatrixXd& Xdot,
                        const SedsLayout& layout, double eps, const SedsParameters& gating = {},
                        const Eigen::MatrixXd& lyapunov = {}, const Eigen::VectorXd& weights = {});
  ~SedsObjectiveFunction();
  SedsObjectiveFunction(const SedsObjectiveFunction&) = delete;
  SedsObjectiveFunction& operator=(const SedsObjectiveFunction&) = delete;

  int num_parameters() const { return layout_.Size(); }
  // theta: (num_parameters). grad: (num_parameters) or nullptr. Returns J.
  // Uses internal scratch: one evaluation at a time per object.
  double Evaluate(const double* theta, double* grad);

  struct Kernel;

 private:
  SedsLayout layout_;
  std::unique_ptr<Kernel> kernel_;
};

}  // namespace kg
