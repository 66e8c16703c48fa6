#pragma once
// Learns a SEDS model from demonstrations: per-demo subsampling, EM on the
// joint (x, xdot) data (K given, or chosen by cross-validation on held-out
// demos with the score of ds_cross_validation.h, optionally together with the
// gating: fixed or optimised), a stable initial guess projected from it, then
// NLopt L-BFGS with analytic gradients over a parametrisation whose every
// point satisfies A_k + A_k^T <= -2 margin I. The result is globally
// asymptotically stable at x* by construction, whatever the optimiser does.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "learn/demos_io/demo_set.h"
#include "learn/demos_io/demo_subsample.h"
#include "learn/seds/ds_cross_validation.h"
#include "learn/seds/seds_objective.h"
#include "learn/seds/seds_parameters.h"
#include "runtime/dynamics/seds_model.h"

namespace kg {

// Why L-BFGS stopped (NLopt's result codes, as a type).
enum class SedsTermination {
  kFunctionTolerance,   // the objective improved by less than relative_tolerance
  kParameterTolerance,  // the parameters moved by less than NLopt's x tolerance
  kMaxEvaluations,      // max_evaluations reached: raise it (--max-evaluations) to go further
  kMaxTime,             // max_seconds reached
  kRoundoffLimited,     // no further progress possible in floating point
  kFailure,             // NLopt failed; the best point seen is kept
};
const char* ToString(SedsTermination termination);
// True for the terminations that mean the optimum was reached.
bool Converged(SedsTermination termination);

struct SedsOptions {
  SedsObjective objective = SedsObjective::kMse;
  // MSE weight of a training point of speed |xdot|: 1 (0, every point alike)
  // or, for speed_weighting = s > 0, (1 + s^2) / (|xdot|^2 / rms^2 + s^2), rms
  // the RMS speed: the error relative to the point's speed, so the slow parts
  // of a motion (its start, its end) count as much for the direction of the
  // flow as the fast middle.
  double speed_weighting = 0;
  int num_components = 0;  // K >= 1, or 0 to choose K by cross-validation in [k_min, k_max]
  // false: the gating means and covariances stay at their EM estimate and
  // L-BFGS fits the priors and the A_k (measured to generalise better on the
  // LASA test demos); true: every parameter, as in the original SEDS.
  bool optimize_gating = false;
  // With K by cross-validation: also choose between the fixed and the
  // optimised gating (each K tried both ways, fixed first; optimize_gating is
  // then ignored).
  bool cv_gating = false;
  int k_min = 1;
  int k_max = 8;
  int cv_folds = 5;                  // folds of whole demos (at most the number of demos, >= 2)
  DsCvOptions cv;                    // what the cross-validation ranks the candidates by
  double relative_margin = 0.01;     // eps of the parametrisation, x the data's rate scale
                                     // (RMS speed / RMS distance to x*); margin = eps in 1/s
  SubsampleOptions subsample;        // training points taken from every demo
  int max_evaluations = 1000;        // objective + gradient evaluations of L-BFGS
  double max_seconds = 0;            // wall-time limit of L-BFGS per fit, 0: none
  double relative_tolerance = 1e-7;  // L-BFGS stops when J improves by less than this fraction
  int lbfgs_memory = 10;             // L-BFGS correction pairs
  int em_restarts = 2;               // k-means++ seedings per K
  double em_regularization = 1e-4;   // EM covariance floor, x the data variance per dim
  std::uint64_t seed = 1;            // EM seeding
  // Optional progress report, called with a short stage text ("EM K = 4",
  // "L-BFGS 200/600") from the calling thread.
  std::function<void(const std::string&)> progress;

  bool IsValid(std::string* error) const;
};

struct SedsSummary {
  int num_components = 0;
  bool optimize_gating =
      false;              // the final fit's gating (chosen by cross-validation with cv_gating)
  std::vector<int> cv_k;  // K values tried by cross-validation (empty when K was given)
  std::vector<bool> cv_optimize_gating;  // their gating (all alike unless cv_gating)
  std::vector<double> cv_rmse;           // their mean held-out velocity RMSE (data units / s)
  std::vector<double> cv_dtw;  // their mean held-out rollout DTW (data units; scores that need it)
  double cv_floor = 0;         // mean held-out kernel-regression RMSE (score kFloor)
  DsCvScore cv_score = DsCvScore::kVelocity;
  int cv_folds = 0;
  int train_points = 0;
  int train_demos = 0;
  int points_per_demo = 0;  // the subsampling used (the automatic choice resolved)
  SubsampleMode subsample_mode = SubsampleMode::kArcLength;
  double initial_cost = 0;  // objective at the EM-derived start (normalised units)
  double final_cost = 0;
  int evaluations = 0;
  SedsTermination termination = SedsTermination::kFailure;
  double em_seconds = 0;            // wall time of EM of the final fit
  double cv_seconds = 0;            // wall time of the cross-validation
  double optimisation_seconds = 0;  // wall time of L-BFGS of the final fit
  double total_seconds = 0;         // wall time of LearnSeds
  double cpu_seconds = 0;           // CPU time of the calling thread during LearnSeds

  std::string BriefReport() const;
};

struct SedsResult {
  SedsModel model;
  SedsSummary summary;
};

// demos: positions in the model frame, velocities per second; target: (D)
// attractor x* in that frame (the origin for demos shifted into the target
// frame). Every demo is subsampled by options.subsample. Throws
// kg::ArgumentError for bad options or too little data (cross-validation
// needs at least 2 demos).
SedsResult LearnSeds(const std::vector<Demo>& demos, const Eigen::VectorXd& target,
                     const SedsOptions& options);

// Fits SEDS on (x, xdot) samples given an initial joint mixture (2D dims:
// positions then velocities). Lower-level entry used by LearnSeds and tests.
// X, Xdot: (D x N) with the target at the origin; eps in the units of X/Xdot.
SedsParameters InitialSedsParameters(const Eigen::MatrixXd& X, const Eigen::MatrixXd& Xdot,
                                     const GaussianMixture& joint, double eps,
                                     SedsObjective objective);

// The optimisation stage SEDS and LPV-DS share: NLopt L-BFGS over the stable
// parametrisation from `init`, with options' evaluation, time and tolerance
// limits (options.progress is called every 50 evaluations). The best point
// seen is kept whatever the optimiser's ending.
struct StableDsOptimisation {
  SedsParameters parameters;  // the best point (fixed gating parts copied from init)
  double initial_cost = 0;
  double final_cost = 0;
  int evaluations = 0;
  SedsTermination termination = SedsTermination::kFailure;
};
StableDsOptimisation OptimiseStableDs(SedsObjectiveFunction& objective, const SedsLayout& layout,
                                      const SedsParameters& init, const SedsOptions& options);

// The model in data units from parameters fitted on normalised data
// (positions / sx, velocities / sv, target at the origin): mu = sx mu' + x*,
// S = sx^2 S', A_k = (sv / sx) P^-1 S_k with S_k the stable matrix of
// (B_k, C_k), margin eps sv / sx. lyapunov: P, or empty for P = I (SEDS).
// demos (data units) give the data box and the demo starts.
SedsModel StableDsModel(const SedsParameters& p, const SedsLayout& layout, double eps, double sx,
                        double sv, const Eigen::VectorXd& target, const Eigen::MatrixXd& lyapunov,
                        const std::vector<Demo>& demos);

// (N) the MSE weights of options.speed_weighting for velocities Xdot (D x N),
// empty when it is 0.
Eigen::VectorXd SpeedWeights(const Eigen::MatrixXd& Xdot, double speed_weighting);

// Mean over the demos of their velocity RMSE under `model`.
double HeldOutRmse(const SedsModel& model, const std::vector<Demo>& demos);

}  // namespace kg
