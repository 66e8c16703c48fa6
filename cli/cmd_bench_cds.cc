// kgrasp bench cds: learn CDS on the shipped reach demos and measure it:
// rollouts from random starts in a 0.6 m box around the grasp point (the half
// behind the object, z > 0, and the 5 cm ball around the grasp left out),
// the same with a 5-10 cm push mid-motion, the approach angle over the last
// 5 cm, and the time of one controller step.

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>

#include "cli/command_registry.h"
#include "cli/progress_line.h"
#include "learn/cds/cds_learner.h"
#include "learn/cds/cds_plot.h"
#include "learn/demos_io/demo_csv.h"
#include "runtime/common/atomic_file.h"
#include "runtime/common/error.h"
#include "runtime/dynamics/cds_controller.h"
#include "viz/figure.h"

namespace kg::cli {
namespace {

struct Options {
  std::string demos = "demos/reach_demos.csv";
  std::string json;
  std::string png;
  int starts = 1000;
  int timing_steps = 200000;
  unsigned seed = 1;
};


int Run(const Options& opt) {
  if (opt.starts < 1 || opt.timing_steps < 1) throw ArgumentError("--starts and --steps >= 1");
  DemoCsvOptions csv;
  csv.target_frame = TargetFrame::kNone;
  const DemoSet set = ReadDemoCsv(opt.demos, csv);
  const auto t0 = std::chrono::steady_clock::now();
  const CdsResult learned = LearnCds(set.demos, CdsOptions());
  const double learn_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const CdsController controller(learned.model);

  std::mt19937 rng(opt.seed);
  std::uniform_real_distribution<double> box(-0.3, 0.3), unit(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  int converged = 0, pushed_converged = 0;
  double max_error = 0, max_angle = 0, max_pushed_angle = 0;
  std::vector<Eigen::MatrixXd> shown;
  ProgressLine progress;
  for (int i = 0; i < opt.starts; ++i) {
    Eigen::Vector3d p0;
    do {
      p0 = Eigen::Vector3d(box(rng), box(rng), box(rng));
    } while (p0.z() > 0 || p0.norm() <= 0.05);
    const CdsRollout r = RolloutCds(controller, p0, Eigen::Quaterniond::Identity(), {});
    converged += r.converged;
    max_error = std::max(max_error, r.final_distance);
    max_angle = std::max(max_angle, r.max_approach_angle_deg);
    if (i < 12) shown.push_back(r.positions);
    CdsRolloutOptions po;
    const Eigen::Vector3d dir = Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)).normalized();
    po.pushes = {{0.2 + 0.6 * unit(rng), (0.05 + 0.05 * unit(rng)) * dir}};
    const CdsRollout rp = RolloutCds(controller, p0, Eigen::Quaterniond::Identity(), po);
    pushed_converged += rp.converged;
    max_pushed_angle = std::max(max_pushed_angle, rp.max_approach_angle_deg);
    if ((i + 1) % 100 == 0) progress.Update("bench cds: " + std::to_string(i + 1) + "/" + std::to_string(opt.starts));
  }
  progress.Finish();

  const CdsReach reach =
      controller.Begin(Eigen::Vector3d(0.2, -0.1, -0.3), Eigen::Quaterniond::Identity());
  Eigen::Vector3d p(0.2, -0.1, -0.3);
  double sink = 0;
  const auto ts = std::chrono::steady_clock::now();
  for (int i = 0; i < opt.timing_steps; ++i) {
    const CdsCommand c = controller.Step(reach, p);
    p = c.p_GE_next;
    if (p.norm() < 1e-3) p = Eigen::Vector3d(0.2, -0.1, -0.3);
    sink += c.q_GE.w();
  }
  const double step_us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - ts).count() /
      opt.timing_steps;

  const double n = opt.starts;
  std::printf("CDS bench on %s (%zu demos): learn %.3f s\n", opt.demos.c_str(), set.demos.size(),
              learn_s);
  std::printf("%d starts: converged %.4f, max final error %.2e m, max approach angle %.2f deg\n",
              opt.starts, converged / n, max_error, max_angle);
  std::printf("pushed 5-10 cm: converged %.4f, max approach angle %.2f deg\n", pushed_converged / n,
              max_pushed_angle);
  std::printf("controller step %.3f us (mean of %d, checksum %.3f)\n", step_us, opt.timing_steps,
              sink);
  if (!opt.json.empty()) {
    nlohmann::json j;
    j["summary"] = {{"starts", opt.starts},
                    {"converged_fraction", converged / n},
                    {"max_final_error_m", max_error},
                    {"max_approach_angle_deg", max_angle},
                    {"perturbed_converged_fraction", pushed_converged / n},
                    {"perturbed_max_approach_angle_deg", max_pushed_angle},
                    {"step_us", step_us},
                    {"learn_s", learn_s},
                    {"constraint_residual_m", learned.summary.constraint_residual}};
    WriteFileAtomically(opt.json, j.dump(2) + "\n");
    std::printf("wrote %s\n", opt.json.c_str());
  }
  std::string png = opt.png;
  if (png.empty() && !opt.json.empty()) {
    png = std::filesystem::path(opt.json).replace_extension(".png").string();
  }
  if (!png.empty()) {
    viz::Figure fig(1000, 900, 2, 2);
    PlotCdsReaches(fig, set.demos, shown, "CDS bench: demos and 12 rollouts from random starts");
    WriteFileAtomically(png, fig.EncodePng());
    std::printf("wrote %s\n", png.c_str());
  }
  return 0;
}

const Registrar kReg(
    "bench cds", "Benchmark CDS: convergence, approach angle, pushes, step time",
    [](CLI::App& app) -> RunFn {
      auto opt = std::make_shared<Options>();
      app.add_option("--demos", opt->demos, "reach demos CSV (grasp frame)")->capture_default_str();
      app.add_option("--json", opt->json, "write figures as JSON here");
      app.add_option("--png", opt->png, "picture (default: JSON path .png)");
      app.add_option("--starts", opt->starts, "random starts")->capture_default_str();
      app.add_option("--steps", opt->timing_steps, "timed controller steps")->capture_default_str();
      app.add_option("--seed", opt->seed, "seed of the starts")->capture_default_str();
      return [opt] { return Run(*opt); };
    });

}  // namespace
}  // namespace kg::cli
