#pragma once
// Gaussian mixture fitting by expectation-maximisation: k-means++ seeding and
// a few Lloyd iterations, then EM with responsibilities in the log domain and
// a covariance floor. Internally works on per-dimension standardised data, so
// the regularisation and the seeding do not depend on the data's units.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string>

#include "runtime/dynamics/gaussian_mixture.h"

namespace kg {

struct EmOptions {
  int num_components = 5;    // K >= 1
  int max_iterations = 200;  // EM iterations per restart
  double tolerance = 1e-6;   // stop when the mean log-likelihood per point gains less (nats)
  double regularization =
      1e-4;                    // added to each covariance diagonal, x the data variance of that dim
  int restarts = 2;            // k-means++ seedings tried; the best final likelihood wins
  int kmeans_iterations = 10;  // Lloyd iterations after seeding
  std::uint64_t seed = 1;      // seeds the k-means++ choices (restart r uses seed + r)
  // Optional projection applied after every M-step, in data units, with the
  // effective point count N_k (K) of each component: a constrained M-step
  // (e.g. CDS's E[xi_A | xi_T = 0] = 0). It must keep the mixture valid.
  std::function<void(GaussianMixture& gmm, const Eigen::VectorXd& counts)> constrain;

  bool IsValid(std::string* error) const;
};

struct EmResult {
  GaussianMixture gmm;
  double log_likelihood = 0;  // total over the points, nats
  int iterations = 0;         // EM iterations of the winning restart
  bool converged = false;     // the tolerance was met before max_iterations
  int num_parameters = 0;     // free parameters: (K-1) + K D + K D(D+1)/2
  double bic = 0;             // -2 log L + num_parameters log N
};

// X: (D x N) points, N > D. Throws kg::ArgumentError for bad options or data.
EmResult FitGmmEm(const Eigen::MatrixXd& X, const EmOptions& options);

struct BicSelection {
  EmResult best;                   // the fit with the lowest BIC
  std::vector<int> k_values;       // every K tried, ascending
  std::vector<double> bic_values;  // their BIC
};

// Fits K = k_min .. k_max (options.num_components is ignored) and keeps the
// lowest BIC.
BicSelection SelectGmmByBic(const Eigen::MatrixXd& X, int k_min, int k_max,
                            const EmOptions& options);

}  // namespace kg
