// kgrasp learn seds: learn a stable dynamical system (SEDS) from a
// demonstration CSV, write it as a model bundle and a PNG of its streamlines.

#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/command_registry.h"
#include "cli/progress_line.h"
#include "learn/demos_io/demo_csv.h"
#include "learn/seds/seds_learner.h"
#include "learn/seds/seds_plot.h"
#include "runtime/bundle/bundle_sections.h"
#include "runtime/bundle/bundle_writer.h"
#include "runtime/common/atomic_file.h"
#include "runtime/common/error.h"
#include "runtime/common/hash.h"
#include "runtime/dynamics/stability_verification.h"

namespace kg::cli {
namespace {

struct Options {
  std::string demos;
  std::string out;
  std::string png;
  int k = 0;
  std::string bic = "2:10";
  std::string objective = "mse";
  std::string target;
  bool optimize_gating = false;
  double margin = SedsOptions().relative_margin;
  std::uint64_t seed = 1;
};

std::vector<double> ParseList(const std::string& text, const std::string& flag) {
  std::vector<double> v;
  std::stringstream ss(text);
  for (std::string cell; std::getline(ss, cell, ',');) {
    char* end = nullptr;
    const double x = std::strtod(cell.c_str(), &end);
    if (cell.empty() || *end != '\0' || !std::isfinite(x)) {
      throw ArgumentError(flag + ": '" + text + "' is not a comma-separated list of numbers");
    }
    v.push_back(x);
  }
  return v;
}

int Run(const Options& opt) {
  // With --target the model lives in the file's frame with x* = target;
  // otherwise each demo is shifted so that its last sample is the origin.
  DemoCsvOptions csv;
  Eigen::VectorXd target;
  if (!opt.target.empty()) {
    const std::vector<double> t = ParseList(opt.target, "--target");
    csv.target_frame = TargetFrame::kNone;
    target = Eigen::Map<const Eigen::VectorXd>(t.data(), static_cast<int>(t.size()));
  }
  const DemoSet set = ReadDemoCsv(opt.demos, csv);
  if (target.size() == 0) target = Eigen::VectorXd::Zero(set.dim());
  if (target.size() != set.dim()) {
    throw ArgumentError("--target has " + std::to_string(target.size()) +
                        " values, the demos have " + std::to_string(set.dim()) + " dimensions");
  }
  SedsOptions so;
  so.num_components = opt.k;
  if (opt.k == 0) {
    if (std::sscanf(opt.bic.c_str(), "%d:%d", &so.bic_k_min, &so.bic_k_max) != 2) {
      throw ArgumentError("--bic: expected KMIN:KMAX, got '" + opt.bic + "'");
    }
  }
  if (opt.objective == "likelihood") {
    so.objective = SedsObjective::kLikelihood;
  } else if (opt.objective != "mse") {
    throw ArgumentError("--objective: expected mse or likelihood, got '" + opt.objective + "'");
  }
  so.optimize_gating = opt.optimize_gating;
  so.relative_margin = opt.margin;
  so.seed = opt.seed;
  ProgressLine progress;
  so.progress = [&](const std::string& stage) { progress.Update("learn seds: " + stage); };
  std::string error;
  if (!so.IsValid(&error)) throw ArgumentError(error);
  std::cerr << "learn seds: " << set.demos.size() << " demos of dimension " << set.dim() << " from "
            << opt.demos << (set.velocities_from_file ? "" : " (velocities differentiated)")
            << "\n";
  const SedsResult res = LearnSeds(set.demos, target, so);
  std::cerr << "\n";
  const VerificationReport report = VerifyStability(res.model, VerificationOptions());

  BundleMeta meta;
  meta.name = std::filesystem::path(opt.demos).stem().string();
  meta.seed = static_cast<std::int64_t>(opt.seed);
  meta.source_hash = HashFile(opt.demos);
  meta.build_params = nlohmann::json{{"command", "learn seds"},
                                     {"demos", opt.demos},
                                     {"K", res.summary.num_components},
                                     {"bic", opt.k == 0 ? opt.bic : ""},
                                     {"objective", opt.objective},
                                     {"optimize_gating", opt.optimize_gating},
                                     {"relative_margin", opt.margin},
                                     {"target", opt.target.empty() ? "last sample" : opt.target}}
                          .dump();
  BundleWriter writer(opt.out, meta);
  h5::Group g = writer.CreateSection(kSedsSection);
  WriteSedsModel(g, res.model);
  writer.Commit();

  std::cout << res.summary.BriefReport() << "\n";
  if (!res.summary.bic_k.empty()) {
    std::cout << "BIC:";
    for (size_t i = 0; i < res.summary.bic_k.size(); ++i) {
      std::printf(" K=%d %.1f", res.summary.bic_k[i], res.summary.bic[i]);
    }
    std::cout << "\n";
  }
  std::cout << "stability margin " << res.model.margin << " 1/s; verification:\n" << report.Text();
  std::cout << "wrote " << opt.out << " (section /seds)\n";
  const std::string png =
      opt.png.empty() ? std::filesystem::path(opt.out).replace_extension(".png").string() : opt.png;
  SedsPlotOptions po;
  po.title = meta.name + ": SEDS (K = " + std::to_string(res.summary.num_components) +
             ") streamlines and demonstrations";
  WriteFileAtomically(png, SedsModelFigure(SedsDs(res.model), set.demos, po).EncodePng());
  std::cout << "wrote " << png << "\n";
  return 0;
}

const Registrar kReg(
    "learn seds", "Learn a globally stable dynamical system (SEDS) from a demonstration CSV",
    [](CLI::App& app) -> RunFn {
      auto opt = std::make_shared<Options>();
      app.add_option("--demos", opt->demos, "CSV demo,t,x,y[,z],[vx,vy[,vz]]")->required();
      app.add_option("-o,--out", opt->out, "model bundle to write (.h5)")->required();
      app.add_option("--png", opt->png, "streamline picture (default: the model path .png)");
      app.add_option("-K", opt->k, "number of Gaussians (default: choose by BIC)");
      app.add_option("--bic", opt->bic, "K range KMIN:KMAX for BIC when -K is not given")
          ->capture_default_str();
      app.add_option("--objective", opt->objective, "mse or likelihood")->capture_default_str();
      app.add_option("--target", opt->target,
                     "attractor x,y,... in the file's frame (default: each demo's last sample)");
      app.add_flag("--optimize-gating", opt->optimize_gating,
                   "also optimise the gating means and covariances (original SEDS)");
      app.add_option("--margin", opt->margin, "stability margin, x the data's rate scale")
          ->capture_default_str();
      app.add_option("--seed", opt->seed, "seed of the EM initialisation")->capture_default_str();
      return [opt] { return Run(*opt); };
    });

}  // namespace
}  // namespace kg::cli
