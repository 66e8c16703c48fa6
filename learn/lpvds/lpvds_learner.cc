#include "learn/lpvds/lpvds_learner.h"

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "learn/gmm/gmm_em.h"
#include "learn/seds/ds_cross_validation.h"
#include "learn/seds/seds_objective.h"
#include "learn/seds/seds_parameters.h"
#include "runtime/common/cpu_clock.h"
#include "runtime/common/error.h"

namespace kg {

const char* ToString(LpvDsClustering clustering) {
  switch (clustering) {
    case LpvDsClustering::kPosition:
      return "position";
    case LpvDsClustering::kDirection:
      return "direction";
    default:
      return "velocity";
  }
}

LpvDsClustering ParseLpvDsClustering(const std::string& text) {
  if (text == "position") return LpvDsClustering::kPosition;
  if (text == "direction") return LpvDsClustering::kDirection;
  if (text == "velocity") return LpvDsClustering::kVelocity;
  throw ArgumentError("clustering: expected position, direction or velocity, got '" + text + "'");
}

bool LpvDsOptions::IsValid(std::string* error) const {
  std::string why;
  if (!seds.IsValid(&why)) {
    why = "seds: " + why;
  } else if (clusterings.empty()) {
    why = "clusterings must hold at least one candidate";
  } else if (!lyapunov.IsValid(&why)) {
    why = "lyapunov: " + why;
  }
  if (error) *error = why;
  return why.empty();
}

std::string LpvDsSummary::BriefReport() const {
  std::ostringstream out;
  out.precision(4);
  out << "LPV-DS: K = " << num_components << ", clustering by " << ToString(clustering);
  if (!cv_k.empty()) {
    out << " (by " << cv_folds << "-fold cross-validation over demos, " << cv_k.size()
        << " candidates)";
  }
  out << ", P eigenvalues";
  if (lyapunov.P.size() > 0) {
    const Eigen::VectorXd ev =
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(lyapunov.P, Eigen::EigenvaluesOnly)
            .eigenvalues();
    for (int i = 0; i < ev.size(); ++i) out << " " << ev(i);
  }
  out << " (samples ascending V: " << 100 * lyapunov.ascending_identity << " % with P = I, "
      << 100 * lyapunov.ascending << " % with P), " << train_points << " training points ("
      << train_demos << " demos, up to " << points_per_demo << " each by "
      << (subsample_mode == SubsampleMode::kTime ? "time" : "arc length") << "), cost "
      << initial_cost << " -> " << final_cost << " in " << evaluations << " evaluations ("
      << ToString(termination) << ")";
  if (cv_seconds > 0) out << ", cross-validation " << cv_seconds << " s";
  out << ", total " << total_seconds << " s (CPU " << cpu_seconds << " s)";
  return out.str();
}

SedsSummary LpvDsSummary::AsSedsSummary() const {
  SedsSummary s;
  s.num_components = num_components;
  s.cv_folds = cv_folds;
  s.train_points = train_points;
  s.train_demos = train_demos;
  s.points_per_demo = points_per_demo;
  s.subsample_mode = subsample_mode;
  s.initial_cost = initial_cost;
  s.final_cost = final_cost;
  s.evaluations = evaluations;
  s.termination = termination;
  s.cv_seconds = cv_seconds;
  s.total_seconds = total_seconds;
  s.cpu_seconds = cpu_seconds;
  return s;
}

namespace {

using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

struct Fit {
  SedsModel model;
  StableDsOptimisation optimisation;
  LyapunovResult lyapunov;
  int train_points = 0;
};

// The data, normalised as SEDS does: one isotropic scale for positions and one
// for velocities, which keeps the Lyapunov constraints unchanged.
struct Normalised {
  Eigen::MatrixXd X, V;  // (D x N), x* = 0
  double sx = 0, sv = 0;
};

Normalised Normalise(const std::vector<Demo>& demos, const Eigen::VectorXd& target) {
  Normalised n;
  Eigen::MatrixXd X, Xdot;
  StackSamples(demos, 1, &X, &Xdot);
  X.colwise() -= target;
  const int D = static_cast<int>(X.rows());
  KG_CHECK_ARG(X.cols() > 2 * D + 1, "too few training points: ", X.cols());
  n.sx = std::sqrt(X.squaredNorm() / X.cols() / D);
  n.sv = std::sqrt(Xdot.squaredNorm() / Xdot.cols() / D);
  KG_CHECK_ARG(n.sx > 0 && n.sv > 0, "demonstrations do not move");
  n.X = X / n.sx;
  n.V = Xdot / n.sv;
  return n;
}

// Steps 2 and 3 for one K and clustering, given P (step 1).
Fit FitWithLyapunov(const std::vector<Demo>& demos, const Eigen::VectorXd& target,
                    const Normalised& data, const LyapunovResult& lyapunov, int K,
                    LpvDsClustering clustering, const LpvDsOptions& options) {
  const SedsOptions& so = options.seds;
  const int D = static_cast<int>(data.X.rows());
  const int N = static_cast<int>(data.X.cols());
  const Eigen::MatrixXd& P = lyapunov.P;
  Eigen::MatrixXd features(clustering == LpvDsClustering::kPosition ? D : 2 * D, N);
  features.topRows(D) = data.X;
  if (clustering == LpvDsClustering::kVelocity) features.bottomRows(D) = data.V;
  if (clustering == LpvDsClustering::kDirection) {
    const double rms_speed = std::sqrt(data.V.squaredNorm() / N);
    for (int n = 0; n < N; ++n) {
      const double s = data.V.col(n).norm();
      features.col(n).tail(D) =
          s > 1e-3 * rms_speed ? Eigen::VectorXd(data.V.col(n) / s) : Eigen::VectorXd::Zero(D);
    }
  }
  EmOptions em;
  em.restarts = so.em_restarts;
  em.regularization = so.em_regularization;
  em.seed = so.seed;
  em.num_components = K;
  const EmResult em_fit = FitGmmEm(features, em);
  const GaussianMixture gating = Marginal(em_fit.gmm, D);

  // Start: per component, the least squares xdot ~ A x through the target
  // weighted by the clustering's posteriors (as SEDS's start is by the joint
  // mixture's), moved into the stable set of P (the symmetric part of P A
  // pushed below -eps).
  const double eps = so.relative_margin;
  Eigen::MatrixXd H(K, N);
  for (int k = 0; k < K; ++k) {
    const Eigen::LLT<Eigen::MatrixXd> llt(em_fit.gmm.covariances[k]);
    const Eigen::MatrixXd L = llt.matrixL();
    const Eigen::MatrixXd E =
        L.triangularView<Eigen::Lower>().solve(features.colwise() - em_fit.gmm.means.col(k));
    H.row(k) = (std::log(em_fit.gmm.priors(k)) - L.diagonal().array().log().sum()) -
               0.5 * E.colwise().squaredNorm().array();
  }
  for (int n = 0; n < N; ++n) {
    H.col(n) = (H.col(n).array() - H.col(n).maxCoeff()).exp();
    H.col(n) /= H.col(n).sum();
  }
  SedsParameters init;
  init.logits = gating.priors.array().log();
  init.means = gating.means;
  const double ridge = 1e-6 * data.X.squaredNorm() / N;
  for (int k = 0; k < K; ++k) {
    init.L.push_back(gating.covariances[k].llt().matrixL());
    const Eigen::MatrixXd Xw = data.X * H.row(k).asDiagonal();
    const Eigen::MatrixXd XX = Xw * data.X.transpose() + ridge * Eigen::MatrixXd::Identity(D, D);
    const Eigen::MatrixXd VX = data.V * Xw.transpose();
    const Eigen::MatrixXd A = XX.ldlt().solve(VX.transpose()).transpose();
    Eigen::MatrixXd B, C;
    StableFactors(P * A, eps, 0.05, &B, &C);
    init.B.push_back(B);
    init.C.push_back(C);
  }
  SedsLayout layout;
  layout.dim = D;
  layout.num_components = K;
  layout.objective = SedsObjective::kMse;
  layout.optimize_gating = false;
  SedsObjectiveFunction objective(data.X, data.V, layout, eps, init, P,
                                  SpeedWeights(data.V, so.speed_weighting));
  Fit fit;
  fit.optimisation = OptimiseStableDs(objective, layout, init, so);
  fit.model =
      StableDsModel(fit.optimisation.parameters, layout, eps, data.sx, data.sv, target, P, demos);
  fit.model.objective = "mse";
  fit.lyapunov = lyapunov;
  fit.train_points = N;
  return fit;
}

LyapunovResult FitLyapunov(const Normalised& data, const LpvDsOptions& options) {
  if (options.learn_lyapunov) return LearnLyapunovMatrix(data.X, data.V, options.lyapunov);
  LyapunovResult r;
  const int D = static_cast<int>(data.X.rows());
  r.P = Eigen::MatrixXd::Identity(D, D);
  return r;
}

}  // namespace

LpvDsResult LearnLpvDs(const std::vector<Demo>& demos, const Eigen::VectorXd& target,
                       const LpvDsOptions& options) {
  const auto t0 = Clock::now();
  const double cpu0 = ThreadCpuSeconds();
  std::string error;
  KG_CHECK_ARG(options.IsValid(&error), "options: ", error);
  KG_CHECK_ARG(!demos.empty(), "no demonstrations");
  const int D = static_cast<int>(demos.front().x.rows());
  KG_CHECK_ARG(D >= 1 && D <= 6, "dimension ", D, " outside [1, 6]");
  KG_CHECK_ARG(target.size() == D, "target has size ", target.size(), ", expected ", D);
  const SedsOptions& so = options.seds;
  const std::vector<Demo> train = SubsampleDemos(demos, so.subsample);
  LpvDsSummary s;
  std::vector<int> ks;
  if (so.num_components > 0) {
    ks.push_back(so.num_components);
  } else {
    for (int k = so.k_min; k <= so.k_max; ++k) ks.push_back(k);
  }
  int chosen_k = ks.front();
  LpvDsClustering chosen_c = options.clusterings.front();
  if (ks.size() * options.clusterings.size() > 1) {
    const int M = static_cast<int>(train.size());
    KG_CHECK_ARG(M >= 2, "choosing K and the clustering by cross-validation needs at least ",
                 "2 demos, got ", M, " (give K and one clustering)");
    const int folds = std::min(so.cv_folds, M);
    s.cv_folds = folds;
    const size_t C = ks.size() * options.clusterings.size();
    std::vector<DsCvFigures> figures(C);
    for (int f = 0; f < folds; ++f) {
      std::vector<Demo> fit, held;
      for (int m = 0; m < M; ++m) (m % folds == f ? held : fit).push_back(train[m]);
      const Normalised data = Normalise(fit, target);
      const LyapunovResult lyapunov = FitLyapunov(data, options);
      const double floor =
          so.cv.NeedsFloor() ? HeldOutFloorRmse(fit, held, so.cv) * held.size() : 0;
      size_t c = 0;
      for (int k : ks) {
        for (LpvDsClustering w : options.clusterings) {
          if (so.progress) {
            so.progress("cross-validation K = " + std::to_string(k) + ", fold " +
                        std::to_string(f + 1) + "/" + std::to_string(folds));
          }
          LpvDsOptions o = options;
          o.seds.progress = nullptr;
          DsCvFigures& fig = figures[c];
          fig.floor += floor;
          try {
            const Fit r = FitWithLyapunov(fit, target, data, lyapunov, k, w, o);
            fig.rmse += HeldOutRmse(r.model, held) * held.size();
            if (so.cv.NeedsRollouts()) fig.dtw += HeldOutDtw(r.model, held, so.cv) * held.size();
          } catch (const ArgumentError&) {
            fig.rmse = fig.dtw = std::numeric_limits<double>::infinity();  // too little data
          }
          ++c;
        }
      }
    }
    size_t c = 0;
    for (int k : ks) {
      for (LpvDsClustering w : options.clusterings) {
        DsCvFigures& fig = figures[c++];
        fig.rmse /= M;
        fig.dtw /= M;
        fig.floor /= M;
        s.cv_k.push_back(k);
        s.cv_clustering.push_back(w);
        s.cv_rmse.push_back(fig.rmse);
        if (so.cv.NeedsRollouts()) s.cv_dtw.push_back(fig.dtw);
      }
    }
    s.cv_floor = figures.front().floor;
    bool finite = false;
    for (double r : s.cv_rmse) finite = finite || std::isfinite(r);
    KG_CHECK_ARG(finite, "too little data for every K in [", ks.front(), ", ", ks.back(), "]");
    const size_t pick = PickCvCandidate(figures, so.cv, &s.cv_score);
    chosen_k = s.cv_k[pick];
    chosen_c = s.cv_clustering[pick];
  }
  const auto t1 = Clock::now();
  if (so.progress) so.progress("fit K = " + std::to_string(chosen_k));
  const Normalised data = Normalise(train, target);
  const Fit fit =
      FitWithLyapunov(train, target, data, FitLyapunov(data, options), chosen_k, chosen_c, options);
  LpvDsResult result;
  result.model = fit.model;
  s.num_components = chosen_k;
  s.clustering = chosen_c;
  s.lyapunov = fit.lyapunov;
  s.train_points = fit.train_points;
  s.train_demos = static_cast<int>(train.size());
  s.points_per_demo = so.subsample.points_per_demo > 0
                          ? so.subsample.points_per_demo
                          : AutomaticPointsPerDemo(static_cast<int>(demos.size()));
  s.subsample_mode = so.subsample.mode;
  s.initial_cost = fit.optimisation.initial_cost;
  s.final_cost = fit.optimisation.final_cost;
  s.evaluations = fit.optimisation.evaluations;
  s.termination = fit.optimisation.termination;
  s.cv_seconds = s.cv_folds > 0 ? Seconds(t0, t1) : 0;
  s.total_seconds = Seconds(t0, Clock::now());
  s.cpu_seconds = ThreadCpuSeconds() - cpu0;
  result.summary = std::move(s);
  return result;
}

}  // namespace kg
