// kgrasp bench sim --json FILE [--png FILE]: figures of the simulated
// hardware (bench/sim/sim_benchmark.h): physics real-time factor with the
// arm, the camera's frame time, the limit-aware IK's solve time, success and
// accuracy against orocos KDL's LMA solver, FK and Jacobian times.

#include <iostream>
#include <memory>

#include "bench/sim/sim_benchmark.h"
#include "cli/command_registry.h"
#include "runtime/common/atomic_file.h"

namespace kg::cli {
namespace {

struct Options {
  SimBenchOptions bench;
  std::string json;
  std::string png;
};

int Run(const Options& opt) {
  for (const std::string& out : {opt.json, opt.png}) {
    if (!out.empty()) CheckOutputFolder(out);
  }
  const SimBenchResult result = RunSimBenchmark(
      opt.bench, [](const std::string& part) { std::cerr << "[bench sim] " << part << "\n"; });
  if (result.grasp_trial_warnings > 0)
    std::cerr << "kgrasp: warning: MuJoCo raised warnings in the grasp trial\n";
  for (const std::string& line : SimBenchReport(result)) std::cout << line << "\n";
  if (!opt.png.empty()) WriteFileAtomically(opt.png, SimBenchFigure(result).EncodePng());
  if (!opt.json.empty()) WriteFileAtomically(opt.json, SimBenchJson(result).dump(2) + "\n");
  return 0;
}

const Registrar kReg(
    "bench sim",
    "Simulated hardware figures: physics real-time factor with the arm, camera frame time, IK "
    "time and accuracy (vs KDL LMA)",
    [](CLI::App& app) -> RunFn {
      auto opt = std::make_shared<Options>();
      app.add_option("--json", opt->json, "write the figures as JSON")->required();
      app.add_option("--png", opt->png, "also write a figure (PNG)");
      app.add_option("--ik-poses", opt->bench.ik_poses, "random reachable poses for the IK figures")
          ->capture_default_str()
          ->check(CLI::PositiveNumber);
      app.add_option("--camera-frames", opt->bench.camera_frames, "frames timed")
          ->capture_default_str()
          ->check(CLI::PositiveNumber);
      app.add_option("--physics-seconds", opt->bench.physics_seconds,
                     "simulated seconds per scenario")
          ->capture_default_str()
          ->check(CLI::PositiveNumber);
      app.add_option("--seed", opt->bench.seed, "seed of the random poses")->capture_default_str();
      return [opt] { return Run(*opt); };
    });

}  // namespace
}  // namespace kg::cli
