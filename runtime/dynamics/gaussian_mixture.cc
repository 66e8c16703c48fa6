#include "runtime/dynamics/gaussian_mixture.h"

#include <Eigen/Cholesky>
#include <cmath>

#include "runtime/common/error.h"

namespace kg {

bool IsValid(const GaussianMixture& gmm, std::string* error) {
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  const int K = gmm.num_components();
  const int D = gmm.dim();
  if (K < 1) return fail("mixture has no components");
  if (D < 1) return fail("mixture has dimension 0");
  if (gmm.means.cols() != K) {
    return fail(internal::Concat("means has ", gmm.means.cols(), " columns, expected K = ", K));
  }
  if (static_cast<int>(gmm.covariances.size()) != K) {
    return fail(internal::Concat(gmm.covariances.size(), " covariances, expected K = ", K));
  }
  if (!gmm.priors.allFinite() || !gmm.means.allFinite()) return fail("non-finite prior or mean");
  if (gmm.priors.minCoeff() <= 0) return fail("a prior is not positive");
  if (std::abs(gmm.priors.sum() - 1.0) > 1e-9) {
    return fail(internal::Concat("priors sum to ", gmm.priors.sum(), ", expected 1"));
  }
  for (int k = 0; k < K; ++k) {
    const Eigen::MatrixXd& S = gmm.covariances[k];
    if (S.rows() != D || S.cols() != D) {
      return fail(internal::Concat("covariance ", k, " is ", S.rows(), " x ", S.cols(),
                                   ", expected ", D, " x ", D));
    }
    if (!S.allFinite()) return fail(internal::Concat("covariance ", k, " is not finite"));
    if ((S - S.transpose()).cwiseAbs().maxCoeff() > 1e-9 * (1.0 + S.cwiseAbs().maxCoeff())) {
      return fail(internal::Concat("covariance ", k, " is not symmetric"));
    }
    Eigen::LLT<Eigen::MatrixXd> llt(S);
    if (llt.info() != Eigen::Success) {
      return fail(internal::Concat("covariance ", k, " is not positive definite"));
    }
  }
  return true;
}

GaussianMixture Marginal(const GaussianMixture& gmm, int n) {
  KG_CHECK_ARG(n >= 1 && n <= gmm.dim(), "n = ", n, " outside [1, ", gmm.dim(), "]");
  GaussianMixture m;
  m.priors = gmm.priors;
  m.means = gmm.means.topRows(n);
  for (const auto& S : gmm.covariances) m.covariances.push_back(S.topLeftCorner(n, n));
  return m;
}

void WriteGaussianMixture(h5::Group& group, const GaussianMixture& gmm) {
  std::string error;
  KG_CHECK_ARG(IsValid(gmm, &error), "invalid mixture: ", error);
  const int K = gmm.num_components();
  const int D = gmm.dim();
  group.WriteVector<double>("priors",
                            std::vector<double>(gmm.priors.data(), gmm.priors.data() + K));
  group.WriteMatrix<double>("means", gmm.means.transpose());
  Eigen::MatrixXd cov(K * D, D);
  for (int k = 0; k < K; ++k) cov.middleRows(k * D, D) = gmm.covariances[k];
  group.WriteMatrix<double>("covariances", cov);
}

GaussianMixture ReadGaussianMixture(const h5::Group& group) {
  GaussianMixture gmm;
  const std::vector<double> priors = group.ReadVector<double>("priors");
  const int K = static_cast<int>(priors.size());
  gmm.priors = Eigen::Map<const Eigen::VectorXd>(priors.data(), K);
  gmm.means = group.ReadMatrix<double>("means", K).transpose();
  const int D = gmm.dim();
  const Eigen::MatrixXd cov =
      group.ReadMatrix<double>("covariances", static_cast<std::int64_t>(K) * D, D);
  for (int k = 0; k < K; ++k) gmm.covariances.push_back(cov.middleRows(k * D, D));
  std::string error;
  if (!IsValid(gmm, &error)) throw InputError(group.Where() + ": " + error);
  return gmm;
}

}  // namespace kg
