#pragma once
// A Gaussian mixture model: K weighted Gaussians in D dimensions. The value
// type shared by learning (EM, SEDS) and the runtime (gating, GMR). Stored in
// a bundle group as
//   priors       (K)          float64, > 0, sums to 1
//   means        (K x D)      float64, row k is the mean of component k
//   covariances  (K*D x D)    float64, rows [k*D, (k+1)*D) hold covariance k

#include <Eigen/Core>
#include <string>
#include <vector>

#include "runtime/bundle/h5.h"

namespace kg {

struct GaussianMixture {
  Eigen::VectorXd priors;                    // (K), each > 0, sum 1
  Eigen::MatrixXd means;                     // (D x K), column k = mean of component k
  std::vector<Eigen::MatrixXd> covariances;  // K of (D x D), symmetric positive definite

  int dim() const { return static_cast<int>(means.rows()); }
  int num_components() const { return static_cast<int>(priors.size()); }
};

// True when sizes agree, values are finite, priors are positive and sum to 1
// (within 1e-9) and every covariance is symmetric positive definite. On
// failure `error` (if given) says which component and what is wrong.
bool IsValid(const GaussianMixture& gmm, std::string* error);

// The marginal over the first `n` dimensions (1 <= n <= D).
GaussianMixture Marginal(const GaussianMixture& gmm, int n);

// Writes priors, means, covariances into `group`. Throws kg::ArgumentError
// when the mixture is not valid.
void WriteGaussianMixture(h5::Group& group, const GaussianMixture& gmm);
// Reads and validates; throws kg::InputError naming the file and dataset.
GaussianMixture ReadGaussianMixture(const h5::Group& group);

}  // namespace kg
