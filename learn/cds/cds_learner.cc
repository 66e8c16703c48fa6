#include "learn/cds/cds_learner.h"

#include <chrono>
#include <cmath>

#include "runtime/common/error.h"

namespace kg {

CdsOptions::CdsOptions() {
  master.num_components = 3;
  slave.num_components = 2;
  inference.num_components = 4;
}

bool CdsOptions::IsValid(std::string* error) const {
  std::string why;
  if (!master.IsValid(&why)) {
    if (error) *error = "master: " + why;
    return false;
  }
  if (!slave.IsValid(&why)) {
    if (error) *error = "slave: " + why;
    return false;
  }
  if (lpv && !lpvds.IsValid(&why)) {
    if (error) *error = "lpvds: " + why;
    return false;
  }
  if (!inference.IsValid(&why)) {
    if (error) *error = "inference: " + why;
    return false;
  }
  if (!(alpha > 0) || !(beta > 0)) {
    if (error) *error = "alpha and beta must be > 0";
    return false;
  }
  return true;
}

CdsSplit SplitReachDemos(const std::vector<Demo>& demos) {
  CdsSplit split;
  int total = 0;
  for (const Demo& d : demos) {
    KG_CHECK_ARG(d.x.rows() == 3 && d.xdot.rows() == 3, "demo ", d.id, " is not 3-D (x, y, z)");
    total += static_cast<int>(d.x.cols());
  }
  split.inference.resize(2, total);
  int col = 0;
  for (const Demo& d : demos) {
    Demo t = d, a = d;
    t.x = d.x.topRows(2);
    t.xdot = d.xdot.topRows(2);
    a.x = d.x.bottomRows(1);
    a.xdot = d.xdot.bottomRows(1);
    split.tangent.push_back(std::move(t));
    split.approach.push_back(std::move(a));
    for (int i = 0; i < d.x.cols(); ++i, ++col) {
      split.inference(0, col) = d.x.col(i).head<2>().norm();
      split.inference(1, col) = d.x(2, i);
    }
  }
  return split;
}

void ConstrainInference(GaussianMixture& g) {
  const int K = g.num_components();
  Eigen::VectorXd log_h(K), c(K);
  for (int k = 0; k < K; ++k) {
    const double srr = g.covariances[k](0, 0);
    const double mr = g.means(0, k);
    log_h(k) = std::log(g.priors(k)) - 0.5 * std::log(srr) - 0.5 * mr * mr / srr;
    c(k) = g.means(1, k) - g.covariances[k](1, 0) / srr * mr;
  }
  const Eigen::VectorXd h = (log_h.array() - log_h.maxCoeff()).exp();
  const Eigen::VectorXd w = h / h.sum();
  const double e = w.dot(c);
  g.means.row(1) -= (e / w.squaredNorm()) * w.transpose();
}

CdsResult LearnCds(const std::vector<Demo>& demos, const CdsOptions& options) {
  std::string error;
  KG_CHECK_ARG(options.IsValid(&error), error);
  const auto start = std::chrono::steady_clock::now();
  const CdsSplit split = SplitReachDemos(demos);
  CdsResult r;
  auto learn = [&](const std::vector<Demo>& demos, int dim, const SedsOptions& so) {
    if (!options.lpv) return LearnSeds(demos, Eigen::VectorXd::Zero(dim), so);
    LpvDsOptions lo = options.lpvds;
    lo.seds = so;
    const LpvDsResult lpv = LearnLpvDs(demos, Eigen::VectorXd::Zero(dim), lo);
    return SedsResult{lpv.model, lpv.summary.AsSedsSummary()};
  };
  SedsResult master = learn(split.tangent, 2, options.master);
  SedsResult slave = learn(split.approach, 1, options.slave);
  EmOptions em = options.inference;
  em.constrain = [](GaussianMixture& g, const Eigen::VectorXd&) { ConstrainInference(g); };
  EmResult inference = FitGmmEm(split.inference, em);
  ConstrainInference(inference.gmm);
  r.model.master = std::move(master.model);
  r.model.slave = std::move(slave.model);
  r.model.inference = std::move(inference.gmm);
  r.model.alpha = options.alpha;
  r.model.beta = options.beta;
  r.summary.master = master.summary;
  r.summary.slave = slave.summary;
  r.summary.inference_components = r.model.inference.num_components();
  r.summary.inference_log_likelihood = inference.log_likelihood;
  r.summary.constraint_residual = std::abs(ConditionalApproach(r.model.inference, 0.0));
  r.summary.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace kg
