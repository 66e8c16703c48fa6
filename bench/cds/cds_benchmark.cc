#include "bench/cds/cds_benchmark.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>

#include "learn/cds/cds_learner.h"
#include "learn/cds/cds_plot.h"
#include "learn/demos_io/demo_csv.h"
#include "runtime/common/error.h"
#include "runtime/dynamics/cds_controller.h"

namespace kg {

bool CdsBenchOptions::IsValid(std::string* error) const {
  std::string why;
  if (starts < 1)
    why = "starts must be >= 1, got " + std::to_string(starts);
  else if (timing_steps < 1)
    why = "timing_steps must be >= 1, got " + std::to_string(timing_steps);
  else if (shown_rollouts < 0)
    why = "shown_rollouts must be >= 0, got " + std::to_string(shown_rollouts);
  if (error) *error = why;
  return why.empty();
}

namespace {

using Clock = std::chrono::steady_clock;

// Mean wall time of one controller step (microseconds), reaching from a
// fixed start and restarting there whenever the grasp is reached.
double TimeControllerStep(const CdsController& controller, int steps, double* checksum) {
  const Eigen::Vector3d p0(0.2, -0.1, -0.3);
  const CdsReach reach = controller.Begin(p0, Eigen::Quaterniond::Identity());
  Eigen::Vector3d p = p0;
  double sink = 0;
  const auto t0 = Clock::now();
  for (int i = 0; i < steps; ++i) {
    const CdsCommand c = controller.Step(reach, p);
    p = c.p_GE_next;
    if (p.norm() < 1e-3) p = p0;
    sink += c.q_GE.w();
  }
  const double us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / steps;
  *checksum = sink;
  return us;
}

}  // namespace

CdsBenchResult RunCdsBenchmark(const CdsBenchOptions& options, const CdsBenchProgress& progress) {
  std::string why;
  KG_CHECK_ARG(options.IsValid(&why), "options: ", why);
  CdsBenchResult result;
  result.options = options;
  DemoCsvOptions csv;
  csv.target_frame = TargetFrame::kNone;
  result.demos = ReadDemoCsv(options.demos, csv).demos;
  const auto t0 = Clock::now();
  const CdsResult learned = LearnCds(result.demos, CdsOptions());
  result.learn_s = std::chrono::duration<double>(Clock::now() - t0).count();
  result.constraint_residual_m = learned.summary.constraint_residual;
  const CdsController controller(learned.model);

  std::mt19937 rng(options.seed);
  std::uniform_real_distribution<double> box(-0.3, 0.3), unit(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  for (int i = 0; i < options.starts; ++i) {
    Eigen::Vector3d p0;
    do {
      p0 = Eigen::Vector3d(box(rng), box(rng), box(rng));
    } while (p0.z() > 0 || p0.norm() <= 0.05);
    const CdsRollout r = RolloutCds(controller, p0, Eigen::Quaterniond::Identity(), {});
    result.converged += r.converged;
    result.max_final_error_m = std::max(result.max_final_error_m, r.final_distance);
    result.max_approach_angle_deg =
        std::max(result.max_approach_angle_deg, r.max_approach_angle_deg);
    if (i < options.shown_rollouts) result.shown.push_back(r.positions);
    CdsRolloutOptions pushed;
    const Eigen::Vector3d dir = Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)).normalized();
    pushed.pushes = {{0.2 + 0.6 * unit(rng), (0.05 + 0.05 * unit(rng)) * dir}};
    const CdsRollout rp = RolloutCds(controller, p0, Eigen::Quaterniond::Identity(), pushed);
    result.pushed_converged += rp.converged;
    result.pushed_max_approach_angle_deg =
        std::max(result.pushed_max_approach_angle_deg, rp.max_approach_angle_deg);
    if (progress) progress(i + 1, options.starts);
  }
  result.step_us = TimeControllerStep(controller, options.timing_steps, &result.step_checksum);
  return result;
}

nlohmann::json CdsBenchJson(const CdsBenchResult& r) {
  nlohmann::json j;
  j["summary"] = {{"starts", r.options.starts},
                  {"converged_fraction", r.converged_fraction()},
                  {"max_final_error_m", r.max_final_error_m},
                  {"max_approach_angle_deg", r.max_approach_angle_deg},
                  {"perturbed_converged_fraction", r.pushed_converged_fraction()},
                  {"perturbed_max_approach_angle_deg", r.pushed_max_approach_angle_deg},
                  {"step_us", r.step_us},
                  {"learn_s", r.learn_s},
                  {"constraint_residual_m", r.constraint_residual_m}};
  return j;
}

std::vector<std::string> CdsBenchReport(const CdsBenchResult& r) {
  std::vector<std::string> out;
  char line[400];
  std::snprintf(line, sizeof(line), "CDS bench on %s (%zu demos): learn %.3f s",
                r.options.demos.c_str(), r.demos.size(), r.learn_s);
  out.push_back(line);
  std::snprintf(line, sizeof(line),
                "%d starts: converged %.4f, max final error %.2e m, max approach angle %.2f deg",
                r.options.starts, r.converged_fraction(), r.max_final_error_m,
                r.max_approach_angle_deg);
  out.push_back(line);
  std::snprintf(line, sizeof(line), "pushed 5-10 cm: converged %.4f, max approach angle %.2f deg",
                r.pushed_converged_fraction(), r.pushed_max_approach_angle_deg);
  out.push_back(line);
  std::snprintf(line, sizeof(line), "controller step %.3f us (mean of %d, checksum %.3f)",
                r.step_us, r.options.timing_steps, r.step_checksum);
  out.push_back(line);
  return out;
}

viz::Figure CdsBenchFigure(const CdsBenchResult& r) {
  return CdsReachFigure(
      r.demos, r.shown,
      "CDS bench: demos and " + std::to_string(r.shown.size()) + " rollouts from random starts");
}

}  // namespace kg
