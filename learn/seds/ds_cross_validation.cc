#include "learn/seds/ds_cross_validation.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "learn/seds/ds_evaluation.h"
#include "runtime/common/error.h"
#include "runtime/dynamics/ds_rollout.h"
#include "runtime/dynamics/seds_ds.h"

namespace kg {

const char* ToString(DsCvScore score) {
  switch (score) {
    case DsCvScore::kVelocity:
      return "velocity";
    case DsCvScore::kRollout:
      return "rollout";
    default:
      return "floor";
  }
}

DsCvScore ParseDsCvScore(const std::string& text) {
  if (text == "velocity") return DsCvScore::kVelocity;
  if (text == "rollout") return DsCvScore::kRollout;
  if (text == "floor") return DsCvScore::kFloor;
  throw ArgumentError("cross-validation score: expected velocity, rollout or floor, got '" + text +
                      "'");
}

bool DsCvOptions::IsValid(std::string* error) const {
  std::string why;
  if (!(floor_tolerance >= 0))
    why = "floor_tolerance must be >= 0";
  else if (!(rollout_dt > 0) || !(rollout_max_time >= rollout_dt))
    why = "need rollout_dt > 0 and rollout_max_time >= rollout_dt";
  else if (floor_bandwidths < 2)
    why = "floor_bandwidths must be >= 2";
  if (error) *error = why;
  return why.empty();
}

double HeldOutDtw(const SedsModel& model, const std::vector<Demo>& held,
                  const DsCvOptions& options) {
  KG_CHECK_ARG(!held.empty(), "no held-out demos");
  const SedsDs ds(model);
  RolloutOptions ro;
  ro.dt = options.rollout_dt;
  ro.max_time = options.rollout_max_time;
  ro.tolerance = 1e-3 * std::max((model.data_max - model.data_min).maxCoeff(), 1e-12);
  ro.record_every = 5;
  double sum = 0;
  for (const Demo& d : held) {
    const Rollout r = RolloutDs(ds, d.x.col(0), ro);
    sum += MeanDtwDistance(r.positions, d.x);
  }
  return sum / static_cast<double>(held.size());
}

double HeldOutFloorRmse(const std::vector<Demo>& fit, const std::vector<Demo>& held,
                        const DsCvOptions& options) {
  KG_CHECK_ARG(!held.empty(), "no held-out demos");
  const KernelRegression floor = FitKernelRegression(fit, options.floor_bandwidths);
  double sum = 0;
  for (const Demo& d : held) {
    const int D = static_cast<int>(d.x.rows());
    double demo = 0;
    for (int n = 0; n < d.x.cols(); ++n) {
      demo += std::sqrt((floor.field(d.x.col(n)) - d.xdot.col(n)).squaredNorm() / D);
    }
    sum += demo / static_cast<double>(d.x.cols());
  }
  return sum / static_cast<double>(held.size());
}

size_t PickCvCandidate(const std::vector<DsCvFigures>& figures, const DsCvOptions& options,
                       std::vector<double>* scores) {
  KG_CHECK_ARG(!figures.empty(), "no candidates");
  const double inf = std::numeric_limits<double>::infinity();
  double best_rmse = inf, best_dtw = inf;
  for (const DsCvFigures& f : figures) {
    if (std::isfinite(f.rmse)) best_rmse = std::min(best_rmse, f.rmse);
    if (std::isfinite(f.dtw)) best_dtw = std::min(best_dtw, f.dtw);
  }
  KG_CHECK_ARG(std::isfinite(best_rmse), "too little data for every candidate");
  std::vector<double> s(figures.size(), inf);
  bool any = false;
  for (size_t i = 0; i < figures.size(); ++i) {
    const DsCvFigures& f = figures[i];
    if (!std::isfinite(f.rmse)) continue;
    switch (options.score) {
      case DsCvScore::kVelocity:
        s[i] = f.rmse;
        break;
      case DsCvScore::kRollout:
        s[i] = f.rmse / best_rmse + f.dtw / best_dtw;
        break;
      case DsCvScore::kFloor:
        if (f.rmse <= (1 + options.floor_tolerance) * f.floor) s[i] = f.dtw;
        break;
    }
    any = any || std::isfinite(s[i]);
  }
  if (!any) {  // kFloor with no candidate close enough to the floor
    DsCvOptions velocity = options;
    velocity.score = DsCvScore::kVelocity;
    return PickCvCandidate(figures, velocity, scores);
  }
  const double best = *std::min_element(s.begin(), s.end());
  size_t pick = 0;
  while (!(s[pick] <= 1.01 * best)) ++pick;
  if (scores) *scores = s;
  return pick;
}

}  // namespace kg
