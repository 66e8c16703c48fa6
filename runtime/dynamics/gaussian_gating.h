#pragma once
// Posterior component weights h_k(x) = pi_k N(x; mu_k, S_k) / sum_j (...)
// of a Gaussian mixture, computed in the log domain (so far from the data,
// where every density underflows, the weights stay well defined: the nearest
// component in Mahalanobis terms takes the weight). Precomputes the inverse
// Cholesky factors at construction; evaluation never allocates.

#include <vector>

#include "runtime/dynamics/gaussian_mixture.h"
#include "runtime/dynamics/small_types.h"

namespace kg {

class GaussianGating {
 public:
  // Throws kg::ArgumentError when the mixture is invalid, its dimension
  // exceeds kMaxDsDim or it has more than kMaxDsComponents components.
  explicit GaussianGating(const GaussianMixture& gmm);

  int dim() const { return dim_; }
  int num_components() const { return static_cast<int>(log_weight_.size()); }

  // x: (D) point in the mixture's frame. Writes h (K), summing to 1, and
  // returns log p(x).
  double Weights(const double* x, double* h) const;

 private:
  int dim_ = 0;
  std::vector<SmallVector> mean_;      // K of (D)
  std::vector<SmallMatrix> inv_chol_;  // K of (D x D), lower: L_k^-1 with S_k = L_k L_k^T
  std::vector<double> log_weight_;     // K: log pi_k - log det L_k - D/2 log(2 pi)
};

}  // namespace kg
