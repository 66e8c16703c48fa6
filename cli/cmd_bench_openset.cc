// kgrasp bench openset --json FILE [--png FILE]: calibration of the
// verification threshold (runtime/perception/cluster_interpretation.h): the
// shipped objects and procedural variants their models do not know, one per
// simulated table-top scene, through the runtime's decision; prints the
// rates against the threshold (bench/ppf/open_set.h).

#include <cstdio>
#include <filesystem>
#include <memory>

#include "bench/ppf/bench_objects.h"
#include "bench/ppf/open_set.h"
#include "cli/command_registry.h"
#include "cli/progress_line.h"
#include "learn/ppf/ppf_model_builder.h"
#include "runtime/common/atomic_file.h"
#include "runtime/common/error.h"

namespace kg::cli {
namespace {

struct Options {
  std::string json;
  std::string png;
  OpenSetOptions bench;
};

int Run(const Options& opt) {
  std::string why;
  if (!opt.bench.IsValid(&why)) throw ArgumentError("bench openset: " + why);
  const std::filesystem::path png = opt.png.empty()
                                        ? std::filesystem::path(opt.json).replace_extension(".png")
                                        : std::filesystem::path(opt.png);
  CheckOutputFolder(opt.json);
  CheckOutputFolder(png);
  ProgressLine progress;
  std::vector<BenchObject> known;
  std::vector<std::shared_ptr<const PpfModel>> models;
  for (BenchObject& b : BenchObjects()) {
    if (b.name == "l_block") continue;  // not a shipped object
    progress.Update("bench openset: building the " + b.name + " model");
    PpfBuildOptions build;
    build.seed = opt.bench.seed;
    models.push_back(
        std::make_shared<const PpfModel>(BuildPpfModel(b.mesh, b.symmetry, b.name, build).model));
    known.push_back(std::move(b));
  }
  const OpenSetResult result =
      RunOpenSet(models, known, opt.bench, [&](const std::string& s) { progress.Update(s); });
  progress.Finish();
  for (const std::string& line : OpenSetReport(result)) std::printf("%s\n", line.c_str());
  if (!opt.json.empty()) {
    WriteFileAtomically(opt.json, OpenSetJson(result).dump(2) + "\n");
    std::printf("wrote %s\n", opt.json.c_str());
    SaveOpenSetFigure(result, png.string());
    std::printf("wrote %s\n", png.string().c_str());
  }
  return 0;
}

const Registrar kReg(
    "bench openset",
    "Calibrate the verification threshold: known objects against unknown variants (ROC table)",
    [](CLI::App& app) -> RunFn {
      auto opt = std::make_shared<Options>();
      app.add_option("--json", opt->json, "write the rates and every trial as JSON here");
      app.add_option("--png", opt->png, "picture (default: JSON path .png)");
      app.add_option("--scenes", opt->bench.scenes_per_object, "scenes per object")
          ->capture_default_str();
      app.add_option("--noise", opt->bench.noise_level, "x the Xtion noise model")
          ->capture_default_str();
      app.add_option("--min-score", opt->bench.interpretation.min_score,
                     "operating point reported first")
          ->capture_default_str();
      app.add_option("--seed", opt->bench.seed, "seed of the scenes and models")
          ->capture_default_str();
      return [opt] { return Run(*opt); };
    });

}  // namespace
}  // namespace kg::cli
