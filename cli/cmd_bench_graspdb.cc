// kgrasp bench graspdb --json FILE: the grasp database of every shipped
// object, timed (bench/graspdb/graspdb_benchmark.h): build seconds,
// hypotheses checked per second, kept grasps and the fraction passing force
// closure. Writes JSON and a PNG.

#include <cstdio>
#include <filesystem>
#include <memory>

#include "bench/graspdb/graspdb_benchmark.h"
#include "cli/command_registry.h"
#include "cli/progress_line.h"
#include "runtime/common/atomic_file.h"
#include "runtime/common/error.h"

namespace kg::cli {
namespace {

struct Options {
  GraspDbBenchOptions bench;
  std::string json;
  std::string png;
};

int Run(const Options& opt) {
  if (!opt.bench.IsValid(nullptr)) throw ArgumentError("--repeats must be >= 1");
  for (const std::string& out : {opt.json, opt.png}) {
    if (!out.empty()) CheckOutputFolder(out);
  }
  ProgressLine progress;
  const GraspDbBenchResult result =
      RunGraspDbBenchmark(opt.bench, [&](const std::string& object, int run, int repeats) {
        progress.Update("[bench graspdb] " + object + " run " + std::to_string(run) + "/" +
                        std::to_string(repeats));
      });
  progress.Finish();
  for (const std::string& line : GraspDbBenchReport(result)) std::printf("%s\n", line.c_str());
  if (!opt.json.empty()) WriteFileAtomically(opt.json, GraspDbBenchJson(result).dump(2) + "\n");
  const std::string png =
      !opt.png.empty()
          ? opt.png
          : (opt.json.empty() ? ""
                              : std::filesystem::path(opt.json).replace_extension(".png").string());
  if (!png.empty()) WriteFileAtomically(png, GraspDbBenchFigure(result).EncodePng());
  if (!opt.json.empty())
    std::printf("wrote %s%s%s\n", opt.json.c_str(), png.empty() ? "" : " and ", png.c_str());
  return 0;
}

const Registrar kReg(
    "bench graspdb",
    "Grasp database of every shipped object: build time, checks/s, kept grasps, force closure",
    [](CLI::App& app) -> RunFn {
      auto opt = std::make_shared<Options>();
      app.add_option("--json", opt->json, "write the figures as JSON here");
      app.add_option("--png", opt->png, "write the bar charts here (default: JSON path .png)");
      app.add_option("--objects", opt->bench.objects, "comma-separated subset (default: all)")
          ->delimiter(',');
      app.add_option("--repeats", opt->bench.repeats,
                     "runs per object; the median build is reported")
          ->capture_default_str();
      return [opt] { return Run(*opt); };
    });

}  // namespace
}  // namespace kg::cli
