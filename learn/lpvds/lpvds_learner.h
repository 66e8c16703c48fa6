#pragma once
// Learns an LPV-DS (Figueroa & Billard 2018, the reference implementation is
// ds-opt) from demonstrations:
//   xdot = sum_k gamma_k(x) A_k (x - x*),   A_k^T P + P A_k < 0 for every k,
// in three steps, each on the per-demo subsampled training points:
//   1. the Lyapunov matrix P (lyapunov_learner.h), or P = I;
//   2. a direction-aware ("physically consistent") GMM: EM on positions
//      stacked with the unit velocity direction, so points close in space
//      but moving differently fall in different components; the position
//      marginal gives the gating gamma_k (the clustering features are a
//      choice: LpvDsClustering);
//   3. the A_k by L-BFGS on the velocity MSE over SEDS's parametrisation with
//      P (A_k = P^-1 S_k, S_k + S_k^T <= -2 eps I): every point of the search
//      space satisfies the Lyapunov constraints exactly, so the constrained
//      problem (an SDP in ds-opt) becomes an unconstrained one; the gating
//      stays at its EM estimate, the priors are fitted with the A_k.
// K and the clustering features are chosen together by cross-validation over
// whole training demos: the smallest K (then the first features in the
// candidate list) whose held-out score is within 1 % of the lowest, by the score of
// seds.cv (ds_cross_validation.h: held-out velocity RMSE, with the rollouts'
// DTW, or the DTW among the candidates near the kernel-regression floor).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "learn/demos_io/demo_set.h"
#include "learn/lpvds/lyapunov_learner.h"
#include "learn/seds/seds_learner.h"
#include "runtime/dynamics/seds_model.h"

namespace kg {

// The features EM clusters the training points by (a full-covariance EM is
// invariant to a scale of any feature, so there is no weight to choose).
enum class LpvDsClustering {
  kPosition,   // positions alone
  kDirection,  // positions and the unit velocity direction (ds-opt's physically consistent GMM)
  kVelocity,   // positions and velocities (SEDS's joint mixture)
};
// "position", "direction" or "velocity". Parse throws kg::ArgumentError.
const char* ToString(LpvDsClustering clustering);
LpvDsClustering ParseLpvDsClustering(const std::string& text);

struct LpvDsOptions {
  // K (num_components, 0: cross-validation over k_min..k_max, cv_folds, cv),
  // margin, speed weighting, subsampling, L-BFGS limits, EM settings, seed and
  // progress, as for SEDS. The objective is always the MSE; optimize_gating is
  // ignored.
  SedsOptions seds;
  // Candidate clustering features; one value skips that part of the search.
  std::vector<LpvDsClustering> clusterings = {LpvDsClustering::kDirection,
                                              LpvDsClustering::kVelocity};
  bool learn_lyapunov = true;  // false: P = I (a SEDS-like LPV-DS)
  LyapunovOptions lyapunov;

  bool IsValid(std::string* error) const;
};

struct LpvDsSummary {
  int num_components = 0;
  LpvDsClustering clustering = LpvDsClustering::kDirection;
  std::vector<int> cv_k;  // (K, clustering) pairs tried, empty when both were given
  std::vector<LpvDsClustering> cv_clustering;
  std::vector<double> cv_score;  // their score (seds.cv.score)
  std::vector<double> cv_rmse;   // their mean held-out velocity RMSE (units / s)
  std::vector<double> cv_dtw;    // their mean held-out DTW distance (units; scores that need it)
  double cv_floor = 0;           // mean held-out kernel-regression RMSE (score kFloor)
  int cv_folds = 0;
  LyapunovResult lyapunov;  // the final fit's P
  int train_points = 0;
  int train_demos = 0;
  int points_per_demo = 0;
  SubsampleMode subsample_mode = SubsampleMode::kArcLength;
  double initial_cost = 0;  // MSE objective at the regression start (normalised units)
  double final_cost = 0;
  int evaluations = 0;
  SedsTermination termination = SedsTermination::kFailure;
  double cv_seconds = 0;
  double total_seconds = 0;
  double cpu_seconds = 0;

  std::string BriefReport() const;
  // The figures a SEDS summary also holds (K, points, costs, evaluations,
  // termination, times), for the callers that report either learner.
  SedsSummary AsSedsSummary() const;
};

struct LpvDsResult {
  SedsModel model;  // kind "lpvds" (P = I when learn_lyapunov is false)
  LpvDsSummary summary;
};

// demos: positions in the model frame, velocities per second; target: (D)
// attractor x*. Throws kg::ArgumentError for bad options or too little data.
LpvDsResult LearnLpvDs(const std::vector<Demo>& demos, const Eigen::VectorXd& target,
                       const LpvDsOptions& options);

}  // namespace kg
