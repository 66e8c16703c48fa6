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
  std::string bic;
  int k = 10;
  std::string objective = "mse";
  int threads = 2;
  std::vector<std::string> shapes;
  int max_train_points = SedsOptions().max_train_points;
  int max_evaluations = SedsOptions().max_evaluations;
  double relative_margin = SedsOptions().relative_margin;
};

void ParseBic(const std::string& text, int* kmin, int* kmax) {
  if (std::sscanf(text.c_str(), "%d:%d", kmin, kmax) != 2 || *kmin < 1 || *kmax < *kmin) {
    throw ArgumentError("--bic: expected KMIN:KMAX with 1 <= KMIN <= KMAX, got '" + text + "'");
  }
}

int Run(const Options& opt) {
  LasaBenchmarkOptions bo;
  bo.data_dir = opt.data;
  bo.threads = opt.threads;
  bo.shapes = opt.shapes;
  bo.seds.num_components = opt.k;
  bo.seds.max_train_points = opt.max_train_points;
  bo.seds.max_evaluations = opt.max_evaluations;
  bo.seds.relative_margin = opt.relative_margin;
  if (!opt.bic.empty()) {
    ParseBic(opt.bic, &bo.seds.bic_k_min, &bo.seds.bic_k_max);
    bo.seds.num_components = 0;
  }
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
      app.add_option("--bic", opt->bic, "choose K by BIC in KMIN:KMAX instead of -K");
      app.add_option("--objective", opt->objective, "mse or likelihood")->capture_default_str();
      app.add_option("--threads", opt->threads, "shapes trained in parallel")
          ->capture_default_str();
      app.add_option("--shapes", opt->shapes, "only these shapes (names without .csv)");
      app.add_option("--max-train-points", opt->max_train_points,
                     "subsampled training points per shape")
          ->capture_default_str();
      app.add_option("--max-evaluations", opt->max_evaluations, "L-BFGS evaluation limit")
          ->capture_default_str();
      app.add_option("--margin", opt->relative_margin, "stability margin, x the data's rate scale")
          ->capture_default_str();
      return [opt] { return Run(*opt); };
    });

}  // namespace
}  // namespace kg::cli
