// kgrasp learn cds: learn a CDS reach-to-grasp model (master and slave SEDS,
// constrained inference mixture) from demonstrations, put in the grasp frame
// (--frame grasp: already there; end: from each demo's end point and final
// motion; poses P.csv: from given grasp poses) and checked to end at the
// origin coming along +z_G; verify the parts and the coupled system, and
// write the /cds bundle section and a PNG of demos against rollouts. A model
// failing verification is not written (exit 1) unless --allow-unverified.

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/command_registry.h"
#include "cli/progress_line.h"
#include "learn/cds/cds_learner.h"
#include "learn/cds/cds_plot.h"
#include "learn/demos_io/demo_clean.h"
#include "learn/demos_io/demo_csv.h"
#include "learn/demos_io/demo_frames.h"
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
  std::string frame = "grasp";
  std::string poses;
  std::string method = "seds";
  double approach_length = 0.05;
  double max_angle = 30;
  bool no_clean = false;
  bool allow_unverified = false;
  CdsOptions cds;
  VerificationOptions verification;
};

int Run(Options opt) {
  std::string error;
  if (!opt.verification.IsValid(&error)) throw ArgumentError(error);
  opt.cds.lpv = opt.method == "lpv";
  DemoCsvOptions csv;
  csv.target_frame = TargetFrame::kNone;
  DemoSet set = ReadDemoCsv(opt.demos, csv);
  if (set.dim() != 3) {
    throw InputError(opt.demos + ": CDS needs 3-D demos (x, y, z), got " +
                     std::to_string(set.dim()) + "-D");
  }
  if (!opt.no_clean) {
    DemoCleanReport report;
    set = CleanDemos(set, DemoCleanOptions(), &report);
    std::cout << report.Text();
  }
  if (opt.frame == "end") {
    ToGraspFrameFromEnd(&set, opt.approach_length);
  } else if (opt.frame == "poses") {
    if (opt.poses.empty()) throw ArgumentError("--frame poses needs --poses P.csv");
    ToGraspFrameFromPoses(&set, opt.poses);
  } else if (opt.frame != "grasp") {
    throw ArgumentError("--frame: expected grasp, end or poses, got '" + opt.frame + "'");
  }
  const GraspFrameCheck frame = CheckGraspFrame(set, opt.approach_length, 0.02, opt.max_angle);
  std::printf(
      "grasp frame (%s): every demo ends within %.3g of the origin, final approach at "
      "most %.1f deg from +z_G\n",
      opt.frame.c_str(), frame.max_end_distance, frame.max_approach_angle_deg);
  ProgressLine progress;
  opt.cds.master.progress = [&](const std::string& s) {
    progress.Update("learn cds: master " + s);
  };
  opt.cds.slave.progress = [&](const std::string& s) { progress.Update("learn cds: slave " + s); };
  if (!opt.cds.IsValid(&error)) throw ArgumentError(error);
  CdsResult res = LearnCds(set.demos, opt.cds);
  progress.Finish();
  const CdsVerificationReport verification = VerifyCds(res.model, opt.verification);
  std::printf("learned in %.3f s: master (%s) %s\n  slave (%s) %s\n", res.summary.seconds,
              res.model.master.kind.c_str(), res.summary.master.BriefReport().c_str(),
              res.model.slave.kind.c_str(), res.summary.slave.BriefReport().c_str());
  std::printf("inference: K = %d, log-likelihood %.1f, |E[xi_A | 0]| = %.2e m\n",
              res.summary.inference_components, res.summary.inference_log_likelihood,
              res.summary.constraint_residual);
  std::cout << verification.Text();
  std::printf("coupled system: slowest convergence %.2f s, worst approach angle %.2f deg\n",
              verification.slowest_convergence, verification.max_approach_angle_deg);
  if (!verification.passed() && !opt.allow_unverified) {
    throw InputError(opt.demos + ": the learned CDS failed verification (" +
                     verification.failed_part() + "), not written (" + opt.out +
                     "); --allow-unverified writes it marked unverified");
  }
  res.model.verified = verification.passed();

  BundleMeta meta;
  meta.name = std::filesystem::path(opt.demos).stem().string();
  meta.seed = static_cast<std::int64_t>(opt.cds.master.seed);
  meta.source_hash = HashFile(opt.demos);
  meta.build_params = nlohmann::json{{"command", "learn cds"},
                                     {"method", opt.method},
                                     {"demos", opt.demos},
                                     {"K_master", opt.cds.master.num_components},
                                     {"K_slave", opt.cds.slave.num_components},
                                     {"K_inference", opt.cds.inference.num_components},
                                     {"alpha", opt.cds.alpha},
                                     {"beta", opt.cds.beta},
                                     {"frame", opt.frame},
                                     {"verified", res.model.verified}}
                          .dump();
  BundleWriter writer(opt.out, meta);
  h5::Group g = writer.CreateSection(kCdsSection);
  WriteCdsModel(g, res.model);
  writer.Commit();

  std::cout << "wrote " << opt.out << " (section /cds" << (res.model.verified ? "" : ", UNVERIFIED")
            << ")\n";

  const std::string png =
      opt.png.empty() ? std::filesystem::path(opt.out).replace_extension(".png").string() : opt.png;
  const viz::Figure figure = CdsDemoRolloutFigure(
      CdsController(res.model), set.demos, meta.name + ": CDS rollouts from the demo starts");
  WriteFileAtomically(png, figure.EncodePng());
  std::cout << "wrote " << png << "\n";
  return 0;
}

const Registrar kReg(
    "learn cds", "Learn a verified CDS reach-to-grasp model from demos (grasp or base frame)",
    [](CLI::App& app) -> RunFn {
      auto opt = std::make_shared<Options>();
      app.add_option("--demos", opt->demos, "CSV demo,t,x,y,z[,vx,vy,vz]")->required();
      app.add_option("--frame", opt->frame,
                     "grasp: demos in the grasp frame; end: grasp frame from each demo's end "
                     "point and final motion; poses: from --poses")
          ->capture_default_str();
      app.add_option("--poses", opt->poses,
                     "grasp poses CSV demo,x,y,z,qw,qx,qy,qz (--frame poses)");
      app.add_option("--approach-length", opt->approach_length,
                     "final stretch (m) defining and checking the approach direction")
          ->capture_default_str();
      app.add_option("--max-angle", opt->max_angle, "largest final approach angle to +z_G, deg")
          ->capture_default_str();
      app.add_flag("--no-clean", opt->no_clean, "learn from the recordings as they are");
      app.add_option("--max-time", opt->verification.max_time,
                     "verification: rollout time limit, s")
          ->capture_default_str();
      app.add_flag(
          "--allow-unverified", opt->allow_unverified,
          "write a model failing verification, marked unverified (the runtime refuses it)");
      app.add_option("-o,--out", opt->out, "model bundle to write (.h5)")->required();
      app.add_option("--png", opt->png, "picture (default: the model path .png)");
      app.add_option("--alpha", opt->cds.alpha, "slave speed factor")->capture_default_str();
      app.add_option("--beta", opt->cds.beta, "coupling gain")->capture_default_str();
      app.add_option("--method", opt->method, "master and slave by seds or lpv (LPV-DS)")
          ->check(CLI::IsMember({"seds", "lpv"}))
          ->capture_default_str();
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
