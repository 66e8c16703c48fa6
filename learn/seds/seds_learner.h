#pragma once
// Learns a SEDS model from demonstrations: EM on the joint (x, xdot) data
// (K given or chosen by BIC), a stable initial guess projected from it, then
// NLopt L-BFGS with analytic gradients over a parametrisation whose every
// point satisfies A_k + A_k^T <= -2 margin I. The result is globally
// asymptotically stable at x* by construction, whatever the optimiser does.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "learn/demos_io/demo_set.h"
#include "learn/seds/seds_parameters.h"
#include "runtime/dynamics/seds_model.h"

namespace kg {

struct SedsOptions {
  SedsObjective objective = SedsObjective::kMse;
  int num_components = 0;  // K >= 1, or 0 to choose K by BIC in [bic_k_min, bic_k_max]
  // false: the gating means and covariances stay at their EM estimate and
  // L-BFGS fits the priors and the A_k (measured to generalise better on the
  // LASA test demos); true: every parameter, as in the original SEDS.
  bool optimize_gating = false;
  int bic_k_min = 2;
  int bic_k_max = 8;
  double relative_margin = 0.01;     // eps of the parametrisation, x the data's rate scale
                                     // (RMS speed / RMS distance to x*); margin = eps in 1/s
  int max_train_points = 500;        // training points: every n-th sample of each demo, n the
                                     // smallest stride that keeps at most this many
  int max_evaluations = 600;         // objective + gradient evaluations of L-BFGS
  double relative_tolerance = 1e-7;  // L-BFGS stops when J improves by less than this fraction
  int lbfgs_memory = 10;             // L-BFGS correction pairs
  int em_restarts = 2;               // k-means++ seedings per K
  double em_regularization = 1e-4;   // EM covariance floor, x the data variance per dim
  std::uint64_t seed = 1;            // EM seeding
  // Optional progress report, called with a short stage text ("EM K = 4",
  // "L-BFGS 200/600") from the calling thread.
  std::function<void(const std::string&)> progress;

  bool IsValid(std::string* error) const;
};

struct SedsSummary {
  int num_components = 0;
  std::vector<int> bic_k;   // K values tried by BIC (empty when K was given)
  std::vector<double> bic;  // their BIC
  int train_points = 0;
  int stride = 1;           // sample stride used for training
  double initial_cost = 0;  // objective at the EM-derived start (normalised units)
  double final_cost = 0;
  int evaluations = 0;
  std::string termination;          // why L-BFGS stopped
  double em_seconds = 0;            // wall time of EM (all K tried)
  double optimisation_seconds = 0;  // wall time of L-BFGS
  double total_seconds = 0;         // wall time of LearnSeds
  double cpu_seconds = 0;           // CPU time of the calling thread during LearnSeds

  std::string BriefReport() const;
};

struct SedsResult {
  SedsModel model;
  SedsSummary summary;
};

// demos: positions in the model frame, velocities per second; target: (D)
// attractor x* in that frame (the origin for demos shifted into the target
// frame). Throws kg::ArgumentError for bad options or too little data.
SedsResult LearnSeds(const std::vector<Demo>& demos, const Eigen::VectorXd& target,
                     const SedsOptions& options);

// Fits SEDS on (x, xdot) samples given an initial joint mixture (2D dims:
// positions then velocities). Lower-level entry used by LearnSeds and tests.
// X, Xdot: (D x N) with the target at the origin; eps in the units of X/Xdot.
SedsParameters InitialSedsParameters(const Eigen::MatrixXd& X, const Eigen::MatrixXd& Xdot,
                                     const GaussianMixture& joint, double eps,
                                     SedsObjective objective);

}  // namespace kg
