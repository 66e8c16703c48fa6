// kgrasp demos reach: write synthetic human-like reach-to-grasp demos (grasp
// frame, see learn/cds/reach_demo_generator.h) as a demonstration CSV.

#include <iostream>
#include <memory>
#include <random>

#include "cli/command_registry.h"
#include "learn/cds/reach_demo_generator.h"
#include "learn/demos_io/demo_csv.h"
#include "runtime/common/error.h"

namespace kg::cli {
namespace {

struct Options {
  std::string out;
  ReachDemoOptions demos;
  unsigned seed = 7;
};

int Run(const Options& opt) {
  std::mt19937 rng(opt.seed);
  const DemoSet set = GenerateReachDemos(opt.demos, rng);
  WriteDemoCsv(opt.out, set);
  std::cout << "wrote " << set.demos.size() << " synthetic reach demos (" << set.num_samples()
            << " samples, grasp frame, approach along +z) to " << opt.out << "\n";
  return 0;
}

const Registrar kReg(
    "demos reach", "Generate synthetic reach-to-grasp demos in the grasp frame",
    [](CLI::App& app) -> RunFn {
      auto opt = std::make_shared<Options>();
      app.add_option("-o,--out", opt->out, "CSV to write")->required();
      app.add_option("-n,--num", opt->demos.num_demos, "number of demos")->capture_default_str();
      app.add_option("--noise", opt->demos.noise, "position noise sd, x the distance to go")
          ->capture_default_str();
      app.add_option("--seed", opt->seed, "random seed")->capture_default_str();
      return [opt] { return Run(*opt); };
    });

}  // namespace
}  // namespace kg::cli
