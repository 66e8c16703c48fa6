#include "learn/seds/seds_learner.h"

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <nlopt.hpp>
#include <sstream>

#include "learn/gmm/gmm_em.h"
#include "learn/seds/ds_metrics.h"
#include "learn/seds/seds_objective.h"
#include "runtime/common/cpu_clock.h"
#include "runtime/common/error.h"

namespace kg {

const char* ToString(SedsTermination t) {
  switch (t) {
    case SedsTermination::kFunctionTolerance:
      return "relative tolerance reached";
    case SedsTermination::kParameterTolerance:
      return "parameter tolerance reached";
    case SedsTermination::kMaxEvaluations:
      return "evaluation limit reached";
    case SedsTermination::kMaxTime:
      return "time limit reached";
    case SedsTermination::kRoundoffLimited:
      return "roundoff limited";
    default:
      return "optimiser failure";
  }
}

bool Converged(SedsTermination t) {
  return t == SedsTermination::kFunctionTolerance || t == SedsTermination::kParameterTolerance ||
         t == SedsTermination::kRoundoffLimited;
}

bool SedsOptions::IsValid(std::string* error) const {
  std::string why;
  if (num_components < 0)
    why = "num_components must be >= 0 (0: choose by cross-validation)";
  else if (num_components == 0 && (k_min < 1 || k_max < k_min)) {
    why = "need 1 <= k_min <= k_max";
  } else if (num_components == 0 && cv_folds < 2)
    why = "cv_folds must be >= 2";
  else if (!cv.IsValid(&why))
    why = "cv: " + why;
  else if (!(speed_weighting >= 0))
    why = "speed_weighting must be >= 0";
  else if (speed_weighting > 0 && objective != SedsObjective::kMse)
    why = "speed_weighting is for the MSE objective";
  else if (!(relative_margin > 0))
    why = "relative_margin must be > 0";
  else if (subsample.points_per_demo != 0 && subsample.points_per_demo < 2)
    why = "points per demo must be 0 (automatic) or >= 2";
  else if (max_evaluations < 1)
    why = "max_evaluations must be >= 1";
  else if (!(max_seconds >= 0))
    why = "max_seconds must be >= 0";
  else if (!(relative_tolerance >= 0))
    why = "relative_tolerance must be >= 0";
  else if (lbfgs_memory < 1)
    why = "lbfgs_memory must be >= 1";
  else if (em_restarts < 1)
    why = "em_restarts must be >= 1";
  else if (!(em_regularization > 0))
    why = "em_regularization must be > 0";
  if (error) *error = why;
  return why.empty();
}

std::string SedsSummary::BriefReport() const {
  std::ostringstream out;
  out.precision(4);
  out << "SEDS: K = " << num_components << ", " << (optimize_gating ? "optimised" : "fixed")
      << " gating";
  if (!cv_k.empty()) {
    out << " (by " << cv_folds << "-fold cross-validation over demos in K = " << cv_k.front()
        << ".." << cv_k.back() << ", score " << ToString(cv_score) << ")";
  }
  out << ", " << train_points << " training points (" << train_demos << " demos, up to "
      << points_per_demo << " each by "
      << (subsample_mode == SubsampleMode::kTime ? "time" : "arc length") << "), cost "
      << initial_cost << " -> " << final_cost << " in " << evaluations << " evaluations ("
      << ToString(termination) << "), EM " << em_seconds << " s, L-BFGS " << optimisation_seconds
      << " s";
  if (cv_seconds > 0) out << ", cross-validation " << cv_seconds << " s";
  out << ", total " << total_seconds << " s (CPU " << cpu_seconds << " s)";
  return out.str();
}

namespace {

using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

struct NloptData {
  SedsObjectiveFunction* objective;
  const SedsOptions* options = nullptr;
  int evaluations = 0;
  double best = std::numeric_limits<double>::infinity();
  std::vector<double> best_theta;
};

double NloptCallback(unsigned n, const double* x, double* grad, void* data) {
  auto* d = static_cast<NloptData*>(data);
  const double J = d->objective->Evaluate(x, grad);
  ++d->evaluations;
  if (d->options->progress && d->evaluations % 50 == 0) {
    d->options->progress("L-BFGS " + std::to_string(d->evaluations) + "/" +
                         std::to_string(d->options->max_evaluations));
  }
  if (J < d->best && std::isfinite(J)) {
    d->best = J;
    d->best_theta.assign(x, x + n);
  }
  return std::isfinite(J) ? J : std::numeric_limits<double>::max();
}

SedsTermination FromNlopt(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS:
    case nlopt::STOPVAL_REACHED:
    case nlopt::FTOL_REACHED:
      return SedsTermination::kFunctionTolerance;
    case nlopt::XTOL_REACHED:
      return SedsTermination::kParameterTolerance;
    case nlopt::MAXEVAL_REACHED:
      return SedsTermination::kMaxEvaluations;
    case nlopt::MAXTIME_REACHED:
      return SedsTermination::kMaxTime;
    default:
      return SedsTermination::kFailure;
  }
}

}  // namespace

SedsParameters InitialSedsParameters(const Eigen::MatrixXd& X, const Eigen::MatrixXd& Xdot,
                                     const GaussianMixture& joint, double eps,
                                     SedsObjective objective) {
  const int D = static_cast<int>(X.rows());
  const int N = static_cast<int>(X.cols());
  const int K = joint.num_components();
  KG_CHECK_ARG(joint.dim() == 2 * D, "joint mixture has dimension ", joint.dim(), ", expected ",
               2 * D);
  // Joint posteriors of the EM mixture weight the per-component regressions.
  Eigen::MatrixXd logp(K, N);
  Eigen::MatrixXd Z(2 * D, N);
  Z << X, Xdot;
  for (int k = 0; k < K; ++k) {
    const Eigen::LLT<Eigen::MatrixXd> llt(joint.covariances[k]);
    const Eigen::MatrixXd L = llt.matrixL();
    const Eigen::MatrixXd E =
        L.triangularView<Eigen::Lower>().solve(Z.colwise() - joint.means.col(k));
    logp.row(k) = (std::log(joint.priors(k)) - L.diagonal().array().log().sum()) -
                  0.5 * E.colwise().squaredNorm().array();
  }
  Eigen::MatrixXd R(K, N);
  for (int n = 0; n < N; ++n) {
    const double m = logp.col(n).maxCoeff();
    R.col(n) = (logp.col(n).array() - m).exp();
    R.col(n) /= R.col(n).sum();
  }
  SedsParameters p;
  p.logits = joint.priors.array().log();
  p.means = joint.means.topRows(D);
  const double ridge = 1e-6 * X.squaredNorm() / N;
  for (int k = 0; k < K; ++k) {
    const Eigen::MatrixXd S = joint.covariances[k].topLeftCorner(D, D);
    p.L.push_back(S.llt().matrixL());
    // Weighted least squares through the target: xdot ~ A_k x.
    const Eigen::MatrixXd Xw = X * R.row(k).asDiagonal();
    const Eigen::MatrixXd XX = Xw * X.transpose() + ridge * Eigen::MatrixXd::Identity(D, D);
    const Eigen::MatrixXd VX = Xdot * Xw.transpose();
    const Eigen::MatrixXd A = XX.ldlt().solve(VX.transpose()).transpose();
    Eigen::MatrixXd B, C;
    StableFactors(A, eps, 0.05, &B, &C);
    p.B.push_back(B);
    p.C.push_back(C);
    if (objective == SedsObjective::kLikelihood) {
      const Eigen::MatrixXd As = StableMatrix(B, C, eps);
      const Eigen::MatrixXd U = Xdot - As * X;
      const double w = std::max(R.row(k).sum(), 1e-12);
      Eigen::MatrixXd Sc = (U * R.row(k).asDiagonal() * U.transpose()) / w;
      Sc.diagonal().array() += 1e-4 * (Xdot.squaredNorm() / N / D);
      p.M.push_back(Sc.llt().matrixL());
    }
  }
  return p;
}

namespace {

// One SEDS fit with K = options.num_components >= 1 on already subsampled demos.
SedsResult FitSeds(const std::vector<Demo>& demos, const Eigen::VectorXd& target,
                   const SedsOptions& options) {
  const auto t0 = Clock::now();
  const int D = static_cast<int>(demos.front().x.rows());
  SedsResult result;
  SedsSummary& s = result.summary;
  Eigen::MatrixXd X, Xdot;
  StackSamples(demos, 1, &X, &Xdot);
  X.colwise() -= target;
  s.train_points = static_cast<int>(X.cols());
  KG_CHECK_ARG(s.train_points > 2 * D + 1, "too few training points: ", s.train_points);

  // One isotropic scale for positions and one for velocities keep the split
  // of A into symmetric and skew parts (hence stability) unchanged.
  const double sx = std::sqrt(X.squaredNorm() / X.cols() / D);
  const double sv = std::sqrt(Xdot.squaredNorm() / Xdot.cols() / D);
  KG_CHECK_ARG(sx > 0 && sv > 0, "demonstrations do not move");
  const Eigen::MatrixXd Xn = X / sx;
  const Eigen::MatrixXd Vn = Xdot / sv;
  const double eps = options.relative_margin;

  EmOptions em;
  em.restarts = options.em_restarts;
  em.regularization = options.em_regularization;
  em.seed = options.seed;
  Eigen::MatrixXd joint_data(2 * D, X.cols());
  joint_data << Xn, Vn;
  if (options.progress) options.progress("EM K = " + std::to_string(options.num_components));
  em.num_components = options.num_components;
  const EmResult em_fit = FitGmmEm(joint_data, em);
  const int K = em_fit.gmm.num_components();
  s.num_components = K;
  const auto t1 = Clock::now();
  s.em_seconds = Seconds(t0, t1);

  const SedsParameters init = InitialSedsParameters(Xn, Vn, em_fit.gmm, eps, options.objective);
  SedsLayout layout;
  layout.dim = D;
  layout.num_components = K;
  layout.objective = options.objective;
  layout.optimize_gating = options.optimize_gating;
  SedsObjectiveFunction objective(Xn, Vn, layout, eps, init, {},
                                  SpeedWeights(Vn, options.speed_weighting));
  const StableDsOptimisation fit = OptimiseStableDs(objective, layout, init, options);
  s.initial_cost = fit.initial_cost;
  s.final_cost = fit.final_cost;
  s.evaluations = fit.evaluations;
  s.termination = fit.termination;
  s.optimisation_seconds = Seconds(t1, Clock::now());
  result.model = StableDsModel(fit.parameters, layout, eps, sx, sv, target, {}, demos);
  result.model.objective = ToString(options.objective);
  return result;
}

}  // namespace

StableDsOptimisation OptimiseStableDs(SedsObjectiveFunction& objective, const SedsLayout& layout,
                                      const SedsParameters& init, const SedsOptions& options) {
  StableDsOptimisation out;
  std::vector<double> theta(objective.num_parameters());
  PackSedsParameters(init, layout, theta.data());
  out.initial_cost = objective.Evaluate(theta.data(), nullptr);
  nlopt::opt opt(nlopt::LD_LBFGS, static_cast<unsigned>(theta.size()));
  NloptData data;
  data.objective = &objective;
  data.options = &options;
  opt.set_min_objective(NloptCallback, &data);
  opt.set_maxeval(options.max_evaluations);
  opt.set_ftol_rel(options.relative_tolerance);
  opt.set_vector_storage(options.lbfgs_memory);
  if (options.max_seconds > 0) opt.set_maxtime(options.max_seconds);
  double fval = 0;
  try {
    out.termination = FromNlopt(opt.optimize(theta, fval));
  } catch (const nlopt::roundoff_limited&) {
    out.termination = SedsTermination::kRoundoffLimited;
  } catch (const std::runtime_error&) {
    out.termination = SedsTermination::kFailure;
  }
  if (!data.best_theta.empty()) theta = data.best_theta;
  out.final_cost = std::isfinite(data.best) ? data.best : out.initial_cost;
  out.evaluations = data.evaluations;
  out.parameters = UnpackSedsParameters(theta.data(), layout, init);
  return out;
}

SedsModel StableDsModel(const SedsParameters& p, const SedsLayout& layout, double eps, double sx,
                        double sv, const Eigen::VectorXd& target, const Eigen::MatrixXd& lyapunov,
                        const std::vector<Demo>& demos) {
  const int D = layout.dim;
  const int K = layout.num_components;
  KG_CHECK_ARG(!demos.empty(), "no demonstrations");
  const Eigen::MatrixXd Pinv =
      lyapunov.size() == 0 ? Eigen::MatrixXd::Identity(D, D) : Eigen::MatrixXd(lyapunov.inverse());
  SedsModel m;
  const Eigen::VectorXd logits = p.logits.array() - p.logits.maxCoeff();
  m.gating.priors = logits.array().exp();
  m.gating.priors /= m.gating.priors.sum();
  m.gating.means = (sx * p.means).colwise() + target;
  const double rate = sv / sx;
  for (int k = 0; k < K; ++k) {
    m.gating.covariances.push_back(sx * sx * p.L[k] * p.L[k].transpose());
    m.A.push_back(rate * Pinv * StableMatrix(p.B[k], p.C[k], eps));
  }
  m.target = target;
  m.margin = eps * rate;
  if (lyapunov.size() != 0) {
    m.kind = "lpvds";
    m.lyapunov = 0.5 * (lyapunov + lyapunov.transpose());
  }
  m.data_min = m.data_max = demos.front().x.col(0);
  m.demo_starts.resize(D, static_cast<int>(demos.size()));
  for (size_t i = 0; i < demos.size(); ++i) {
    m.data_min = m.data_min.cwiseMin(demos[i].x.rowwise().minCoeff());
    m.data_max = m.data_max.cwiseMax(demos[i].x.rowwise().maxCoeff());
    m.demo_starts.col(static_cast<int>(i)) = demos[i].x.col(0);
  }
  return m;
}

Eigen::VectorXd SpeedWeights(const Eigen::MatrixXd& Xdot, double speed_weighting) {
  if (speed_weighting == 0 || Xdot.cols() == 0) return {};
  const double s2 = speed_weighting * speed_weighting;
  const double ms = Xdot.squaredNorm() / Xdot.cols();
  KG_CHECK_ARG(ms > 0, "the velocities are all zero");
  return (1 + s2) / (Xdot.colwise().squaredNorm().transpose().array() / ms + s2);
}

double HeldOutRmse(const SedsModel& model, const std::vector<Demo>& demos) {
  const SedsDs ds(model);
  double sum = 0;
  for (const Demo& d : demos) sum += VelocityRmse(ds, d.x, d.xdot);
  return sum / static_cast<double>(demos.size());
}

SedsResult LearnSeds(const std::vector<Demo>& demos, const Eigen::VectorXd& target,
                     const SedsOptions& options) {
  const auto t0 = Clock::now();
  const double cpu0 = ThreadCpuSeconds();
  std::string error;
  KG_CHECK_ARG(options.IsValid(&error), "options: ", error);
  KG_CHECK_ARG(!demos.empty(), "no demonstrations");
  const int D = static_cast<int>(demos.front().x.rows());
  KG_CHECK_ARG(D >= 1 && D <= 6, "dimension ", D, " outside [1, 6]");
  KG_CHECK_ARG(target.size() == D, "target has size ", target.size(), ", expected ", D);
  const std::vector<Demo> train = SubsampleDemos(demos, options.subsample);
  SedsOptions final_options = options;
  std::vector<int> cv_k;
  std::vector<bool> cv_gating;
  std::vector<double> cv_rmse, cv_dtw;
  double cv_floor = 0;
  int folds = 0;
  if (options.num_components == 0) {
    const int M = static_cast<int>(train.size());
    KG_CHECK_ARG(M >= 2, "choosing K by cross-validation needs at least 2 demos, got ", M,
                 " (give K)");
    folds = std::min(options.cv_folds, M);
    for (int k = options.k_min; k <= options.k_max; ++k) {
      for (bool free_gating : {false, true}) {
        if (!options.cv_gating && free_gating != options.optimize_gating) continue;
        cv_k.push_back(k);
        cv_gating.push_back(free_gating);
      }
    }
    std::vector<DsCvFigures> figures(cv_k.size());
    for (int f = 0; f < folds; ++f) {
      std::vector<Demo> fit, held;
      for (int m = 0; m < M; ++m) (m % folds == f ? held : fit).push_back(train[m]);
      const double floor =
          options.cv.NeedsFloor() ? HeldOutFloorRmse(fit, held, options.cv) * held.size() : 0;
      for (size_t c = 0; c < cv_k.size(); ++c) {
        if (options.progress) {
          options.progress("cross-validation K = " + std::to_string(cv_k[c]) + ", fold " +
                           std::to_string(f + 1) + "/" + std::to_string(folds));
        }
        SedsOptions o = options;
        o.num_components = cv_k[c];
        o.optimize_gating = cv_gating[c];
        o.progress = nullptr;
        DsCvFigures& fig = figures[c];
        fig.floor += floor;
        try {
          const SedsModel model = FitSeds(fit, target, o).model;
          fig.rmse += HeldOutRmse(model, held) * held.size();
          if (options.cv.NeedsRollouts())
            fig.dtw += HeldOutDtw(model, held, options.cv) * held.size();
        } catch (const ArgumentError&) {
          fig.rmse = fig.dtw = std::numeric_limits<double>::infinity();  // too little data for K
        }
      }
    }
    for (DsCvFigures& fig : figures) {
      fig.rmse /= M;
      fig.dtw /= M;
      fig.floor /= M;
      cv_rmse.push_back(fig.rmse);
      if (options.cv.NeedsRollouts()) cv_dtw.push_back(fig.dtw);
    }
    cv_floor = figures.front().floor;
    bool finite = false;
    for (double r : cv_rmse) finite = finite || std::isfinite(r);
    KG_CHECK_ARG(finite, "too little data for every K in [", options.k_min, ", ", options.k_max,
                 "]");
    const size_t pick = PickCvCandidate(figures, options.cv, nullptr);
    final_options.num_components = cv_k[pick];
    final_options.optimize_gating = cv_gating[pick];
  }
  const auto t1 = Clock::now();
  SedsResult result = FitSeds(train, target, final_options);
  SedsSummary& s = result.summary;
  s.cv_k = std::move(cv_k);
  s.cv_optimize_gating = std::move(cv_gating);
  s.optimize_gating = final_options.optimize_gating;
  s.cv_rmse = std::move(cv_rmse);
  s.cv_dtw = std::move(cv_dtw);
  s.cv_floor = cv_floor;
  s.cv_score = options.cv.score;
  s.cv_folds = folds;
  s.cv_seconds = folds > 0 ? Seconds(t0, t1) : 0;
  s.train_demos = static_cast<int>(train.size());
  s.points_per_demo = options.subsample.points_per_demo > 0
                          ? options.subsample.points_per_demo
                          : AutomaticPointsPerDemo(static_cast<int>(demos.size()));
  s.subsample_mode = options.subsample.mode;
  s.total_seconds = Seconds(t0, Clock::now());
  s.cpu_seconds = ThreadCpuSeconds() - cpu0;
  return result;
}

}  // namespace kg
