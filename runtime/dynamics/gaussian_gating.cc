#include "runtime/dynamics/gaussian_gating.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>

#include "runtime/common/error.h"

namespace kg {

GaussianGating::GaussianGating(const GaussianMixture& gmm) : dim_(gmm.dim()) {
  std::string error;
  KG_CHECK_ARG(IsValid(gmm, &error), "invalid mixture: ", error);
  KG_CHECK_ARG(dim_ <= kMaxDsDim, "dimension ", dim_, " exceeds ", kMaxDsDim);
  KG_CHECK_ARG(gmm.num_components() <= kMaxDsComponents, gmm.num_components(),
               " components exceed ", kMaxDsComponents);
  const double half_log_2pi = 0.5 * std::log(2.0 * M_PI);
  for (int k = 0; k < gmm.num_components(); ++k) {
    const Eigen::MatrixXd L = gmm.covariances[k].llt().matrixL();
    const Eigen::MatrixXd L_inv =
        L.triangularView<Eigen::Lower>().solve(Eigen::MatrixXd::Identity(dim_, dim_));
    mean_.emplace_back(gmm.means.col(k));
    inv_chol_.emplace_back(L_inv.triangularView<Eigen::Lower>());
    log_weight_.push_back(std::log(gmm.priors(k)) - L.diagonal().array().log().sum() -
                          dim_ * half_log_2pi);
  }
}

double GaussianGating::Weights(const double* x, double* h) const {
  const int K = num_components();
  double max_log = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < K; ++k) {
    const double* mu = mean_[k].data();
    const SmallMatrix& Li = inv_chol_[k];
    double q = 0;
    for (int i = 0; i < dim_; ++i) {
      double z = 0;
      for (int j = 0; j <= i; ++j) z += Li(i, j) * (x[j] - mu[j]);
      q += z * z;
    }
    h[k] = log_weight_[k] - 0.5 * q;
    if (h[k] > max_log) max_log = h[k];
  }
  double sum = 0;
  for (int k = 0; k < K; ++k) {
    h[k] = std::exp(h[k] - max_log);
    sum += h[k];
  }
  const double inv = 1.0 / sum;
  for (int k = 0; k < K; ++k) h[k] *= inv;
  return max_log + std::log(sum);
}

}  // namespace kg
