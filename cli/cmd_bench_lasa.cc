// kgrasp bench lasa: SEDS on the LASA handwriting benchmark, 30 shapes
// (bench/lasa/lasa_benchmark.h), figures against the stored SEDS results,
// JSON and a PNG grid.

#include <cstdio>
#include <filesystem>
#include <memory>

#include "bench/lasa/lasa_benchmark.h"
#include "cli/command_registry.h"
#include "cli/progress_line.h"
#include "runtime/common/atomic_file.h"
#include "runtime/common/error.h"

namespace kg::cli {
namespace {

struct Options {
  std::string data = "../shared/data/lasa";
  std::string json;
  std::string png;
  std::string k_range;
  int k = LasaBenchSedsOptions().num_components;
  std::string objective = "mse";
  std::string method = "seds";
  int threads = 2;
  std::vector<std::string> shapes;
  int points_per_demo = LasaBenchSedsOptions().subsample.points_per_demo;
  int max_evaluations = LasaBenchSedsOptions().max_evaluations;
  double relative_margin = LasaBenchSedsOptions().relative_margin;
};

void ParseKRange(const std::string& text, int* kmin, int* kmax) {
  if (std::sscanf(text.c_str(), "%d:%d", kmin, kmax) != 2 || *kmin < 1 || *kmax < *kmin) {
    throw ArgumentError("--k-range: expected KMIN:KMAX with 1 <= KMIN <= KMAX, got '" + text + "'");
  }
}

int Run(const Options& opt) {
  LasaBenchmarkOptions bo;
  bo.data_dir = opt.data;
  bo.threads = opt.threads;
  bo.shapes = opt.shapes;
  bo.seds = LasaBenchSedsOptions();
  bo.seds.num_components = opt.k;
  bo.seds.subsample.points_per_demo = opt.points_per_demo;
  bo.seds.max_evaluations = opt.max_evaluations;
  bo.seds.relative_margin = opt.relative_margin;
  if (!opt.k_range.empty()) {
    ParseKRange(opt.k_range, &bo.seds.k_min, &bo.seds.k_max);
    bo.seds.num_components = 0;
  }
  bo.lpv = opt.method == "lpv";
  if (opt.objective == "likelihood") {
    bo.seds.objective = SedsObjective::kLikelihood;
  } else if (opt.objective != "mse") {
    throw ArgumentError("--objective: expected mse or likelihood, got '" + opt.objective + "'");
  }
  ProgressLine progress;
  const LasaBenchmarkResult res =
      RunLasaBenchmark(bo, [&](int done, int total, const std::string& name) {
        progress.Update("[" + std::to_string(done) + "/" + std::to_string(total) + "] " + name);
      });
  progress.Finish();
  for (const std::string& line : LasaBenchReport(res)) std::printf("%s\n", line.c_str());
  if (!opt.json.empty()) {
    WriteFileAtomically(opt.json, LasaBenchJson(res).dump(2) + "\n");
    std::printf("wrote %s\n", opt.json.c_str());
  }
  std::string png = opt.png;
  if (png.empty() && !opt.json.empty())
    png = std::filesystem::path(opt.json).replace_extension(".png").string();
  if (!png.empty()) {
    WriteFileAtomically(png, LasaBenchFigure(res).EncodePng());
    std::printf("wrote %s\n", png.c_str());
  }
  return 0;
}

const Registrar kReg(
    "bench lasa",
    "SEDS on the 30 LASA handwriting shapes: accuracy, stability, training time vs. stored SEDS",
    [](CLI::App& app) -> RunFn {
      auto opt = std::make_shared<Options>();
      app.add_option("--data", opt->data, "LASA CSV folder (not copied into the project)")
          ->capture_default_str();
      app.add_option("--json", opt->json, "write figures as JSON here");
      app.add_option("--png", opt->png, "PNG grid of the 30 models (default: JSON path .png)");
      app.add_option("-K", opt->k, "number of components")->capture_default_str();
      app.add_option("--k-range", opt->k_range,
                     "choose K by cross-validation over the training demos in KMIN:KMAX");
      app.add_option("--objective", opt->objective, "mse or likelihood")->capture_default_str();
      app.add_option("--method", opt->method, "seds or lpv (LPV-DS)")
          ->check(CLI::IsMember({"seds", "lpv"}))
          ->capture_default_str();
      app.add_option("--threads", opt->threads, "shapes trained in parallel")
          ->capture_default_str();
      app.add_option("--shapes", opt->shapes, "only these shapes (names without .csv)");
      app.add_option("--points-per-demo", opt->points_per_demo,
                     "training points per demo (uniform in time)")
          ->capture_default_str();
      app.add_option("--max-evaluations", opt->max_evaluations, "L-BFGS evaluation limit")
          ->capture_default_str();
      app.add_option("--margin", opt->relative_margin, "stability margin, x the data's rate scale")
          ->capture_default_str();
      return [opt] { return Run(*opt); };
    });

}  // namespace
}  // namespace kg::cli
