#include "learn/gmm/gmm_em.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>
#include <random>

#include "runtime/common/error.h"

namespace kg {

bool EmOptions::IsValid(std::string* error) const {
  std::string why;
  if (num_components < 1)
    why = "num_components must be >= 1";
  else if (max_iterations < 1)
    why = "max_iterations must be >= 1";
  else if (!(tolerance >= 0))
    why = "tolerance must be >= 0";
  else if (!(regularization > 0))
    why = "regularization must be > 0";
  else if (restarts < 1)
    why = "restarts must be >= 1";
  else if (kmeans_iterations < 0)
    why = "kmeans_iterations must be >= 0";
  if (error) *error = why;
  return why.empty();
}

namespace {

// k-means++ seeding plus Lloyd iterations; returns the (D x K) centres.
Eigen::MatrixXd KMeansPlusPlus(const Eigen::MatrixXd& Y, int K, int iterations,
                               std::mt19937_64& rng) {
  const int N = static_cast<int>(Y.cols());
  Eigen::MatrixXd C(Y.rows(), K);
  std::uniform_int_distribution<int> pick(0, N - 1);
  C.col(0) = Y.col(pick(rng));
  Eigen::VectorXd d2 = (Y.colwise() - C.col(0)).colwise().squaredNorm().transpose();
  for (int k = 1; k < K; ++k) {
    const double total = d2.sum();
    int chosen = pick(rng);
    if (total > 0) {
      double u = std::uniform_real_distribution<double>(0.0, total)(rng);
      for (int n = 0; n < N; ++n) {
        u -= d2(n);
        if (u <= 0) {
          chosen = n;
          break;
        }
      }
    }
    C.col(k) = Y.col(chosen);
    d2 = d2.cwiseMin((Y.colwise() - C.col(k)).colwise().squaredNorm().transpose());
  }
  Eigen::VectorXi label(N);
  for (int it = 0; it < iterations; ++it) {
    for (int n = 0; n < N; ++n) {
      (C.colwise() - Y.col(n)).colwise().squaredNorm().minCoeff(&label(n));
    }
    Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(Y.rows(), K);
    Eigen::VectorXd count = Eigen::VectorXd::Zero(K);
    for (int n = 0; n < N; ++n) {
      sum.col(label(n)) += Y.col(n);
      count(label(n)) += 1;
    }
    for (int k = 0; k < K; ++k) {
      if (count(k) > 0) C.col(k) = sum.col(k) / count(k);
    }
  }
  return C;
}

struct Fit {
  GaussianMixture gmm;  // standardised units
  double log_likelihood = -std::numeric_limits<double>::infinity();
  int iterations = 0;
  bool converged = false;
};

// Log-densities (K x N) of every component at every point.
double LogResponsibilities(const GaussianMixture& g, const Eigen::MatrixXd& Y, Eigen::MatrixXd* R) {
  const int K = g.num_components();
  const int D = g.dim();
  const int N = static_cast<int>(Y.cols());
  R->resize(K, N);
  const double c = 0.5 * D * std::log(2.0 * M_PI);
  for (int k = 0; k < K; ++k) {
    const Eigen::LLT<Eigen::MatrixXd> llt(g.covariances[k]);
    const Eigen::MatrixXd L = llt.matrixL();
    const Eigen::MatrixXd Z = L.triangularView<Eigen::Lower>().solve(Y.colwise() - g.means.col(k));
    R->row(k) = (std::log(g.priors(k)) - L.diagonal().array().log().sum() - c) -
                0.5 * Z.colwise().squaredNorm().array();
  }
  double total = 0;
  for (int n = 0; n < N; ++n) {
    const double m = R->col(n).maxCoeff();
    const double lse = m + std::log((R->col(n).array() - m).exp().sum());
    R->col(n) = (R->col(n).array() - lse).exp();
    total += lse;
  }
  return total;
}

// One M-step from responsibilities R (K x N) on standardised data Y.
void MStep(const Eigen::MatrixXd& Y, const Eigen::MatrixXd& R, double reg, GaussianMixture* g,
           Eigen::VectorXd* counts) {
  const int K = static_cast<int>(R.rows());
  const int D = static_cast<int>(Y.rows());
  const double N = static_cast<double>(Y.cols());
  *counts = R.rowwise().sum();
  g->priors = counts->cwiseMax(1e-10 * N) / counts->cwiseMax(1e-10 * N).sum();
  g->means.resize(D, K);
  g->covariances.resize(K);
  for (int k = 0; k < K; ++k) {
    const double nk = std::max((*counts)(k), 1e-300);
    g->means.col(k) = Y * R.row(k).transpose() / nk;
    const Eigen::MatrixXd C = Y.colwise() - g->means.col(k);
    g->covariances[k] = (C * R.row(k).asDiagonal() * C.transpose()) / nk;
    g->covariances[k].diagonal().array() += reg;
    if ((*counts)(k) < 1e-8 * N) g->covariances[k] = Eigen::MatrixXd::Identity(D, D);
  }
}

GaussianMixture Rescale(const GaussianMixture& g, const Eigen::VectorXd& mean,
                        const Eigen::VectorXd& scale) {
  GaussianMixture out = g;
  out.means = (g.means.array().colwise() * scale.array()).matrix().colwise() + mean;
  for (auto& S : out.covariances) S = scale.asDiagonal() * S * scale.asDiagonal();
  return out;
}

GaussianMixture Standardise(const GaussianMixture& g, const Eigen::VectorXd& mean,
                            const Eigen::VectorXd& scale) {
  const Eigen::VectorXd inv = scale.cwiseInverse();
  GaussianMixture out = g;
  out.means = (g.means.colwise() - mean).array().colwise() * inv.array();
  for (auto& S : out.covariances) S = inv.asDiagonal() * S * inv.asDiagonal();
  return out;
}

}  // namespace

EmResult FitGmmEm(const Eigen::MatrixXd& X, const EmOptions& options) {
  std::string error;
  KG_CHECK_ARG(options.IsValid(&error), "options: ", error);
  const int D = static_cast<int>(X.rows());
  const int N = static_cast<int>(X.cols());
  const int K = options.num_components;
  KG_CHECK_ARG(D >= 1 && N > D, "need N > D points, got D = ", D, ", N = ", N);
  KG_CHECK_ARG(N >= K, "need at least K = ", K, " points, got ", N);
  KG_CHECK_ARG(X.allFinite(), "X has non-finite values");
  const Eigen::VectorXd mean = X.rowwise().mean();
  Eigen::VectorXd scale = ((X.colwise() - mean).rowwise().squaredNorm() / N).cwiseSqrt();
  const double floor = std::max(scale.maxCoeff(), 1e-300) * 1e-9;
  scale = scale.cwiseMax(floor);
  const Eigen::MatrixXd Y = (X.colwise() - mean).array().colwise() / scale.array();

  Fit best;
  Eigen::MatrixXd R;
  Eigen::VectorXd counts;
  for (int restart = 0; restart < options.restarts; ++restart) {
    std::mt19937_64 rng(options.seed + static_cast<std::uint64_t>(restart));
    Fit fit;
    const Eigen::MatrixXd C = KMeansPlusPlus(Y, K, options.kmeans_iterations, rng);
    // Hard assignment to the nearest centre gives the first M-step.
    R = Eigen::MatrixXd::Zero(K, N);
    for (int n = 0; n < N; ++n) {
      int k = 0;
      (C.colwise() - Y.col(n)).colwise().squaredNorm().minCoeff(&k);
      R(k, n) = 1;
    }
    MStep(Y, R, options.regularization, &fit.gmm, &counts);
    auto constrain = [&] {
      if (!options.constrain) return;
      GaussianMixture data_units = Rescale(fit.gmm, mean, scale);
      options.constrain(data_units, counts);
      fit.gmm = Standardise(data_units, mean, scale);
    };
    constrain();
    double previous = -std::numeric_limits<double>::infinity();
    for (int it = 1; it <= options.max_iterations; ++it) {
      const double ll = LogResponsibilities(fit.gmm, Y, &R);
      fit.iterations = it;
      fit.log_likelihood = ll;
      if (std::abs(ll - previous) < options.tolerance * N) {
        fit.converged = true;
        break;
      }
      previous = ll;
      MStep(Y, R, options.regularization, &fit.gmm, &counts);
      constrain();
    }
    if (!fit.converged) fit.log_likelihood = LogResponsibilities(fit.gmm, Y, &R);
    if (fit.log_likelihood > best.log_likelihood) best = fit;
  }
  EmResult result;
  result.gmm = Rescale(best.gmm, mean, scale);
  // Likelihood in data units: subtract log |scale| per point.
  result.log_likelihood = best.log_likelihood - N * scale.array().log().sum();
  result.iterations = best.iterations;
  result.converged = best.converged;
  result.num_parameters = (K - 1) + K * D + K * D * (D + 1) / 2;
  result.bic =
      -2.0 * result.log_likelihood + result.num_parameters * std::log(static_cast<double>(N));
  return result;
}

BicSelection SelectGmmByBic(const Eigen::MatrixXd& X, int k_min, int k_max,
                            const EmOptions& options) {
  KG_CHECK_ARG(k_min >= 1 && k_max >= k_min, "need 1 <= k_min <= k_max, got ", k_min, ":", k_max);
  BicSelection sel;
  for (int k = k_min; k <= k_max; ++k) {
    EmOptions o = options;
    o.num_components = k;
    EmResult r = FitGmmEm(X, o);
    sel.k_values.push_back(k);
    sel.bic_values.push_back(r.bic);
    if (k == k_min || r.bic < sel.best.bic) sel.best = std::move(r);
  }
  return sel;
}

}  // namespace kg
