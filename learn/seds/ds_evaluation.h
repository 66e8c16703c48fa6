#pragma once
// Evaluation of a learned dynamical system (SEDS, or the coupled CDS) on
// demonstrations it was not trained on, against the floor a model of
// velocity from position can reach on them: an unconstrained Gaussian-kernel
// (Nadaraya-Watson) regression of the training velocities, its bandwidth
// chosen by leave-one-demo-out cross-validation on the training demos.
// Everything is in the model frame (the attractor at the origin).
//   vrmse        sqrt(mean over test samples |f(x_n) - xdot_n|^2)
//   dtw          per test demo, the DTW alignment of the rollout from its
//                start with it; the mean distance along the alignment
//   final        |x| at the end of each rollout (converged or at max_time)
//   duration     rollout time / demo time to come within `reach_fraction`
//                x the start distance of the attractor
//   converged    fraction of rollouts from the test starts and from random
//                starts in their box (grown by 10 % each way) that reach
//                |x| < tolerance within max_time

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "learn/demos_io/demo_set.h"

namespace kg {

// f(x): (D) -> (D), model units per second.
using VectorField = std::function<Eigen::VectorXd(const Eigen::VectorXd&)>;

struct DsEvaluationOptions {
  double dt = 0.01;              // s, Euler step of the rollouts
  double max_time = 30.0;        // s per rollout
  double tolerance = 0;          // model units; 0: 1e-3 x the test data range
  double reach_fraction = 0.02;  // duration: within this x the start distance
  int random_starts = 20;        // extra convergence starts
  int bandwidths = 24;           // kernel-regression bandwidths tried (log grid)
  std::uint64_t seed = 1;

  bool IsValid(std::string* error) const;
};

struct DsDemoFigures {
  int id = 0;
  double vrmse = 0;           // model units / s
  double baseline_vrmse = 0;  // with training demos, else 0
  double dtw = 0;             // model units
  double final_distance = 0;
  double rollout_seconds = 0;  // to the reach radius
  double demo_seconds = 0;
  bool converged = false;
};

struct DsEvaluation {
  std::vector<DsDemoFigures> demos;
  double vrmse = 0;
  double baseline_vrmse = 0;      // 0 without training demos
  double baseline_bandwidth = 0;  // model units
  double dtw = 0;                 // mean over the test demos
  double final_distance = 0;      // mean
  double duration_ratio = 0;      // mean of rollout / demo
  double converged_fraction = 0;
  int convergence_rollouts = 0;
  std::vector<Eigen::MatrixXd> rollouts;  // (D x N) from each test demo's start
};

// test, train: demos in the model frame (train may be empty). Throws
// kg::ArgumentError for bad options, no test demos or mismatched dimensions.
DsEvaluation EvaluateDs(const VectorField& f, const std::vector<Demo>& test,
                        const std::vector<Demo>& train, const DsEvaluationOptions& options);

// The Gaussian-kernel regression of the training velocities: the bandwidth
// (from `bandwidths` log-spaced values) with the lowest leave-one-demo-out
// velocity RMSE, and that regression as a field.
struct KernelRegression {
  double bandwidth = 0;
  double cv_rmse = 0;
  VectorField field;
};
KernelRegression FitKernelRegression(const std::vector<Demo>& train, int bandwidths);

// The mean distance along the optimal DTW alignment of the columns of a and b.
double MeanDtwDistance(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);

}  // namespace kg
