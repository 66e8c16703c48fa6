// kgrasp learn cds: learn a CDS reach-to-grasp model (master and slave SEDS,
// constrained inference mixture) from demonstrations in the grasp frame,
// write the /cds bundle section and a PNG of demos against rollouts.

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/command_registry.h"
#include "cli/progress_line.h"
#include "learn/cds/cds_learner.h"
#include "learn/cds/cds_plot.h"
#include "learn/demos_io/demo_csv.h"
#include "runtime/bundle/bundle_sections.h"
#include "runtime/bundle/bundle_writer.h"
#include "runtime/common/atomic_file.h"
#include "runtime/common/error.h"
#include "runtime/common/hash.h"
#include "runtime/dynamics/cds_controller.h"
#include "runtime/dynamics/stability_verification.h"

namespace kg::cli {
namespace {

struct Options {
  std::string demos;
  std::string out;
  std::string png;
  CdsOptions cds;
};

int Run(Options opt) {
  DemoCsvOptions csv;
  csv.target_frame = TargetFrame::kNone;
  const DemoSet set = ReadDemoCsv(opt.demos, csv);
  if (set.dim() != 3) {
    throw InputError(opt.demos + ": CDS needs 3-D demos (x, y, z in the grasp frame), got " +
                     std::to_string(set.dim()) + "-D");
  }
  ProgressLine progress;
  opt.cds.master.progress = [&](const std::string& s) {
    progress.Update("learn cds: master " + s);
  };
  opt.cds.slave.progress = [&](const std::string& s) { progress.Update("learn cds: slave " + s); };
  std::string error;
  if (!opt.cds.IsValid(&error)) throw ArgumentError(error);
  const CdsResult res = LearnCds(set.demos, opt.cds);
  std::cerr << "\n";
  const CdsVerificationReport verification = VerifyCds(res.model, VerificationOptions());

  BundleMeta meta;
  meta.name = std::filesystem::path(opt.demos).stem().string();
  meta.seed = static_cast<std::int64_t>(opt.cds.master.seed);
  meta.source_hash = HashFile(opt.demos);
  meta.build_params = nlohmann::json{
      {"command", "learn cds"},
      {"demos", opt.demos},
      {"K_master", opt.cds.master.num_components},
      {"K_slave", opt.cds.slave.num_components},
      {"K_inference", opt.cds.inference.num_components},
      {"alpha", opt.cds.alpha},
      {"beta",
       opt.cds.beta}}.dump();
  BundleWriter writer(opt.out, meta);
  h5::Group g = writer.CreateSection(kCdsSection);
  WriteCdsModel(g, res.model);
  writer.Commit();

  std::printf("learned in %.3f s: master %s\n  slave %s\n", res.summary.seconds,
              res.summary.master.BriefReport().c_str(), res.summary.slave.BriefReport().c_str());
  std::printf("inference: K = %d, log-likelihood %.1f, |E[xi_A | 0]| = %.2e m\n",
              res.summary.inference_components, res.summary.inference_log_likelihood,
              res.summary.constraint_residual);
  std::cout << verification.Text();
  std::cout << "wrote " << opt.out << " (section /cds)\n";

  const std::string png =
      opt.png.empty() ? std::filesystem::path(opt.out).replace_extension(".png").string() : opt.png;
  const viz::Figure figure = CdsDemoRolloutFigure(
      CdsController(res.model), set.demos, meta.name + ": CDS rollouts from the demo starts");
  WriteFileAtomically(png, figure.EncodePng());
  std::cout << "wrote " << png << "\n";
  return 0;
}

const Registrar kReg(
    "learn cds", "Learn a CDS reach-to-grasp model from demos in the grasp frame",
    [](CLI::App& app) -> RunFn {
      auto opt = std::make_shared<Options>();
      app.add_option("--demos", opt->demos, "CSV demo,t,x,y,z[,vx,vy,vz] in the grasp frame")
          ->required();
      app.add_option("-o,--out", opt->out, "model bundle to write (.h5)")->required();
      app.add_option("--png", opt->png, "picture (default: the model path .png)");
      app.add_option("--alpha", opt->cds.alpha, "slave speed factor")->capture_default_str();
      app.add_option("--beta", opt->cds.beta, "coupling gain")->capture_default_str();
      app.add_option("--k-master", opt->cds.master.num_components, "Gaussians of the master")
          ->capture_default_str();
      app.add_option("--k-slave", opt->cds.slave.num_components, "Gaussians of the slave")
          ->capture_default_str();
      app.add_option("-K,--k-inference", opt->cds.inference.num_components,
                     "Gaussians of the inference model")
          ->capture_default_str();
      return [opt] { return Run(*opt); };
    });

}  // namespace
}  // namespace kg::cli
