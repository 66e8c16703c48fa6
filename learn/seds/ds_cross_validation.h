#pragma once
// How the learners (SEDS, LPV-DS) rank candidate settings by cross-validation
// over whole demos: each candidate is fitted on the other folds and scored on
// the held-out demos by
//   rmse   the mean held-out velocity RMSE (VelocityRmse per demo);
//   dtw    the mean held-out DTW distance of the rollout from each held-out
//          demo's start to that demo (MeanDtwDistance), when the score needs it;
//   floor  the mean held-out velocity RMSE of the unconstrained kernel
//          regression fitted on the same folds (FitKernelRegression), when the
//          score needs it: what a model of velocity from position reaches there.
// The scores:
//   kVelocity  rmse; the first candidate within 1 % of the lowest;
//   kRollout   rmse / lowest rmse + dtw / lowest dtw; the first within 1 %;
//   kFloor     among the candidates with rmse <= (1 + floor_tolerance) floor
//              (no more velocity error than the price of the stability guarantee),
//              the first whose dtw is within 1 % of the lowest of them; when no
//              candidate is that close to the floor, kVelocity's choice.
// Candidates are listed simplest first (smallest K first), so "the first
// within 1 %" makes a larger model earn its parameters.

#include <string>
#include <vector>

#include "learn/demos_io/demo_set.h"
#include "runtime/dynamics/seds_model.h"

namespace kg {

enum class DsCvScore { kVelocity, kRollout, kFloor };
// "velocity", "rollout" or "floor". Parse throws kg::ArgumentError.
const char* ToString(DsCvScore score);
DsCvScore ParseDsCvScore(const std::string& text);

struct DsCvOptions {
  DsCvScore score = DsCvScore::kVelocity;
  double floor_tolerance = 0.05;   // kFloor: allowed held-out RMSE above the held-out floor
  double rollout_dt = 0.01;        // s, Euler step of the held-out rollouts
  double rollout_max_time = 30.0;  // s
  int floor_bandwidths = 24;       // kernel-regression bandwidths tried for the floor

  bool IsValid(std::string* error) const;
  bool NeedsRollouts() const { return score != DsCvScore::kVelocity; }
  bool NeedsFloor() const { return score == DsCvScore::kFloor; }
};

// One candidate's held-out figures, each the mean over all held-out demos.
struct DsCvFigures {
  double rmse = 0;   // units / s
  double dtw = 0;    // units (0 unless the score needs rollouts)
  double floor = 0;  // units / s (0 unless the score needs the floor)
};

// Mean over `held` of the DTW distance of the rollout of `model` from each
// demo's start to the demo (Euler, options' step and time limit, stopping
// within 1e-3 x the model's data range of x*, every 5th state kept).
double HeldOutDtw(const SedsModel& model, const std::vector<Demo>& held,
                  const DsCvOptions& options);

// Mean over `held` of the velocity RMSE (as VelocityRmse) of the kernel
// regression of the `fit` demos' velocities (bandwidth by leave-one-demo-out
// cross-validation on them).
double HeldOutFloorRmse(const std::vector<Demo>& fit, const std::vector<Demo>& held,
                        const DsCvOptions& options);

// The index of the chosen candidate by options.score; scores (optional) gets
// each candidate's score (kFloor: its dtw, infinite when it is not close
// enough to the floor). Throws kg::ArgumentError when no candidate has a
// finite rmse.
size_t PickCvCandidate(const std::vector<DsCvFigures>& figures, const DsCvOptions& options,
                       std::vector<double>* scores);

}  // namespace kg
