#include "learn/seds/ds_evaluation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <random>

#include "learn/demos_io/demo_subsample.h"
#include "learn/seds/ds_metrics.h"
#include "runtime/common/error.h"

namespace kg {

bool DsEvaluationOptions::IsValid(std::string* error) const {
  std::string why;
  if (!(dt > 0))
    why = "dt must be > 0";
  else if (!(max_time >= dt))
    why = "max_time must be >= dt";
  else if (!(tolerance >= 0))
    why = "tolerance must be >= 0";
  else if (!(reach_fraction > 0 && reach_fraction < 1))
    why = "reach_fraction must be in (0, 1)";
  else if (random_starts < 0)
    why = "random_starts must be >= 0";
  else if (bandwidths < 2)
    why = "bandwidths must be >= 2";
  if (error) *error = why;
  return why.empty();
}

double MeanDtwDistance(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  const DtwAlignment alignment = AlignDtw(a, b);
  return alignment.cost / alignment.pairs;
}

namespace {

struct Stack {
  Eigen::MatrixXd X, V;
  std::vector<int> demo;  // index of the demo of each column
};

Stack StackDemos(const std::vector<Demo>& demos) {
  Stack s;
  int n = 0;
  for (const Demo& d : demos) n += static_cast<int>(d.x.cols());
  const int D = static_cast<int>(demos.front().x.rows());
  s.X.resize(D, n);
  s.V.resize(D, n);
  int c = 0;
  for (size_t m = 0; m < demos.size(); ++m) {
    for (int i = 0; i < demos[m].x.cols(); ++i, ++c) {
      s.X.col(c) = demos[m].x.col(i);
      s.V.col(c) = demos[m].xdot.col(i);
      s.demo.push_back(static_cast<int>(m));
    }
  }
  return s;
}

// Nadaraya-Watson at x over the columns of s (skipping demo `skip`).
Eigen::VectorXd Regress(const Stack& s, const Eigen::VectorXd& x, double h, int skip) {
  const double inv = -0.5 / (h * h);
  double best = std::numeric_limits<double>::infinity();
  std::vector<double> d2(s.X.cols());
  for (int n = 0; n < s.X.cols(); ++n) {
    d2[n] = (s.X.col(n) - x).squaredNorm();
    if (s.demo[n] != skip) best = std::min(best, d2[n]);
  }
  Eigen::VectorXd acc = Eigen::VectorXd::Zero(x.size());
  double wsum = 0;
  for (int n = 0; n < s.X.cols(); ++n) {
    if (s.demo[n] == skip) continue;
    const double w = std::exp(inv * (d2[n] - best));  // shifted: no underflow to 0/0
    acc += w * s.V.col(n);
    wsum += w;
  }
  return wsum > 0 ? Eigen::VectorXd(acc / wsum) : Eigen::VectorXd::Zero(x.size());
}

double Rmse(const VectorField& f, const std::vector<Demo>& demos) {
  double sum = 0;
  int n = 0;
  for (const Demo& d : demos) {
    for (int i = 0; i < d.x.cols(); ++i, ++n) sum += (f(d.x.col(i)) - d.xdot.col(i)).squaredNorm();
  }
  return std::sqrt(sum / std::max(n, 1));
}

struct Run {
  Eigen::MatrixXd positions;
  bool converged = false;
  double final_distance = 0;
  double reach_time = -1;  // s to the reach radius, -1 if never
};

Run Rollout(const VectorField& f, const Eigen::VectorXd& x0, double dt, double max_time,
            double tolerance, double reach_radius, bool record) {
  Run r;
  std::vector<Eigen::VectorXd> xs{x0};
  Eigen::VectorXd x = x0;
  const int steps = static_cast<int>(std::ceil(max_time / dt));
  for (int k = 0; k <= steps; ++k) {
    const double dist = x.norm();
    if (r.reach_time < 0 && dist < reach_radius) r.reach_time = k * dt;
    if (dist < tolerance) {
      r.converged = true;
      break;
    }
    if (k == steps || !std::isfinite(dist)) break;
    x += dt * f(x);
    if (record) xs.push_back(x);
  }
  r.final_distance = x.norm();
  if (record) {
    r.positions.resize(x0.size(), static_cast<int>(xs.size()));
    for (size_t i = 0; i < xs.size(); ++i) r.positions.col(static_cast<int>(i)) = xs[i];
  }
  return r;
}

}  // namespace

KernelRegression FitKernelRegression(const std::vector<Demo>& train, int bandwidths) {
  KG_CHECK_ARG(train.size() >= 2, "the kernel-regression floor needs >= 2 training demos, got ",
               train.size());
  KG_CHECK_ARG(bandwidths >= 2, "bandwidths must be >= 2");
  // At most about 4000 points in all, the same number from every demo.
  SubsampleOptions so;
  so.mode = SubsampleMode::kTime;
  so.points_per_demo = std::max(2, 4000 / static_cast<int>(train.size()));
  auto stack = std::make_shared<Stack>(StackDemos(SubsampleDemos(train, so)));
  const double range = (stack->X.rowwise().maxCoeff() - stack->X.rowwise().minCoeff()).norm();
  KG_CHECK_ARG(range > 0, "the training demos do not move");
  KernelRegression best;
  best.cv_rmse = std::numeric_limits<double>::infinity();
  for (int b = 0; b < bandwidths; ++b) {
    const double h = range * 0.002 * std::pow(250.0, static_cast<double>(b) / (bandwidths - 1));
    double sum = 0;
    for (int n = 0; n < stack->X.cols(); ++n) {
      sum += (Regress(*stack, stack->X.col(n), h, stack->demo[n]) - stack->V.col(n)).squaredNorm();
    }
    const double rmse = std::sqrt(sum / stack->X.cols());
    if (rmse < best.cv_rmse) {
      best.cv_rmse = rmse;
      best.bandwidth = h;
    }
  }
  const double h = best.bandwidth;
  best.field = [stack, h](const Eigen::VectorXd& x) { return Regress(*stack, x, h, -1); };
  return best;
}

DsEvaluation EvaluateDs(const VectorField& f, const std::vector<Demo>& test,
                        const std::vector<Demo>& train, const DsEvaluationOptions& options) {
  std::string error;
  KG_CHECK_ARG(options.IsValid(&error), "options: ", error);
  KG_CHECK_ARG(!test.empty(), "no test demos");
  const int D = static_cast<int>(test.front().x.rows());
  for (const auto* set : {&test, &train}) {
    for (const Demo& d : *set) {
      KG_CHECK_ARG(d.x.rows() == D && d.x.cols() >= 2, "demo ", d.id, " has dimension ", d.x.rows(),
                   " and ", d.x.cols(), " samples, expected ", D, " and >= 2");
    }
  }
  DsEvaluation ev;
  KernelRegression floor;
  if (!train.empty()) {
    floor = FitKernelRegression(train, options.bandwidths);
    ev.baseline_bandwidth = floor.bandwidth;
  }
  Eigen::VectorXd lo = test.front().x.col(0), hi = lo;
  for (const Demo& d : test) {
    lo = lo.cwiseMin(d.x.rowwise().minCoeff());
    hi = hi.cwiseMax(d.x.rowwise().maxCoeff());
  }
  const double tol = options.tolerance > 0 ? options.tolerance : 1e-3 * (hi - lo).norm();
  int converged = 0;
  Eigen::VectorXd slo = test.front().x.col(0), shi = slo;
  for (const Demo& d : test) {
    DsDemoFigures fig;
    fig.id = d.id;
    fig.vrmse = Rmse(f, {d});
    if (floor.field) fig.baseline_vrmse = Rmse(floor.field, {d});
    const Eigen::VectorXd x0 = d.x.col(0);
    slo = slo.cwiseMin(x0);
    shi = shi.cwiseMax(x0);
    const double radius = options.reach_fraction * x0.norm();
    const Run r = Rollout(f, x0, options.dt, options.max_time, tol, radius, true);
    fig.dtw = MeanDtwDistance(r.positions, d.x);
    fig.final_distance = r.final_distance;
    fig.converged = r.converged;
    fig.rollout_seconds = r.reach_time >= 0 ? r.reach_time : options.max_time;
    int i = 0;
    while (i + 1 < d.x.cols() && d.x.col(i).norm() >= radius) ++i;
    fig.demo_seconds = d.t(i) - d.t(0);
    converged += r.converged ? 1 : 0;
    ev.rollouts.push_back(r.positions);
    ev.demos.push_back(fig);
  }
  ev.vrmse = Rmse(f, test);
  if (floor.field) ev.baseline_vrmse = Rmse(floor.field, test);
  double ratio = 0;
  for (const auto& fig : ev.demos) {
    ev.dtw += fig.dtw;
    ev.final_distance += fig.final_distance;
    ratio += fig.rollout_seconds / std::max(fig.demo_seconds, 1e-9);
  }
  const double M = static_cast<double>(ev.demos.size());
  ev.dtw /= M;
  ev.final_distance /= M;
  ev.duration_ratio = ratio / M;
  const Eigen::VectorXd grow =
      0.1 * (shi - slo).cwiseMax(Eigen::VectorXd::Constant(D, 1e-3 * (hi - lo).norm()));
  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int n = 0; n < options.random_starts; ++n) {
    Eigen::VectorXd x0(D);
    for (int k = 0; k < D; ++k)
      x0(k) = slo(k) - grow(k) + (shi(k) - slo(k) + 2 * grow(k)) * unit(rng);
    converged += Rollout(f, x0, options.dt, options.max_time, tol, 0, false).converged ? 1 : 0;
  }
  ev.convergence_rollouts = static_cast<int>(test.size()) + options.random_starts;
  ev.converged_fraction = static_cast<double>(converged) / ev.convergence_rollouts;
  return ev;
}

}  // namespace kg
