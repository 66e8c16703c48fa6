// kgrasp bench cds: learn CDS on the shipped reach demos and measure it
// (bench/cds/cds_benchmark.h): convergence from random starts, with pushes,
// the approach angle over the last 5 cm, the controller's step time.

#include <cstdio>
#include <filesystem>
#include <memory>

#include "bench/cds/cds_benchmark.h"
#include "cli/command_registry.h"
#include "cli/progress_line.h"
#include "runtime/common/atomic_file.h"
#include "runtime/common/error.h"

namespace kg::cli {
namespace {

struct Options {
  CdsBenchOptions bench;
  std::string demos = CdsBenchOptions().demos.string();
  std::string json;
  std::string png;
};

int Run(Options opt) {
  opt.bench.demos = opt.demos;
  if (!opt.bench.IsValid(nullptr)) throw ArgumentError("--starts and --steps >= 1");
  ProgressLine progress;
  const CdsBenchResult result = RunCdsBenchmark(opt.bench, [&](int done, int total) {
    if (done % 100 == 0)
      progress.Update("bench cds: " + std::to_string(done) + "/" + std::to_string(total));
  });
  progress.Finish();
  for (const std::string& line : CdsBenchReport(result)) std::printf("%s\n", line.c_str());
  if (!opt.json.empty()) {
    WriteFileAtomically(opt.json, CdsBenchJson(result).dump(2) + "\n");
    std::printf("wrote %s\n", opt.json.c_str());
  }
  std::string png = opt.png;
  if (png.empty() && !opt.json.empty())
    png = std::filesystem::path(opt.json).replace_extension(".png").string();
  if (!png.empty()) {
    WriteFileAtomically(png, CdsBenchFigure(result).EncodePng());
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
      app.add_option("--starts", opt->bench.starts, "random starts")->capture_default_str();
      app.add_option("--steps", opt->bench.timing_steps, "timed controller steps")
          ->capture_default_str();
      app.add_option("--seed", opt->bench.seed, "seed of the starts")->capture_default_str();
      return [opt] { return Run(*opt); };
    });

}  // namespace
}  // namespace kg::cli
