// kgrasp ds evaluate MODEL --demos TEST.csv [--train TRAIN.csv]: how a
// learned SEDS or CDS model does on demonstrations it was not trained on
// (velocity RMSE, DTW of rollouts, final distance, duration ratio,
// convergence from a start box) and, given the training demos, the
// kernel-regression floor beside it. JSON and a three-projection PNG.

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/command_registry.h"
#include "learn/demos_io/demo_clean.h"
#include "learn/demos_io/demo_csv.h"
#include "learn/demos_io/demo_frames.h"
#include "learn/seds/ds_evaluation.h"
#include "learn/seds/ds_projection_plot.h"
#include "runtime/bundle/bundle_reader.h"
#include "runtime/bundle/bundle_sections.h"
#include "runtime/common/atomic_file.h"
#include "runtime/common/error.h"
#include "runtime/dynamics/cds_controller.h"
#include "runtime/dynamics/seds_ds.h"

namespace kg::cli {
namespace {

struct Options {
  std::string model;
  std::string demos;
  std::string train;
  std::string json;
  std::string png;
  std::string frame = "end";
  std::string units = "m";
  bool no_clean = false;
  DsEvaluationOptions eval;
};

// Reads, cleans and puts the demos in the model's frame.
std::vector<Demo> LoadDemos(const std::string& file, const Options& opt, bool cds, int dim) {
  DemoCsvOptions csv;
  csv.target_frame = TargetFrame::kNone;
  DemoSet set = ReadDemoCsv(file, csv);
  if (set.dim() != dim) {
    throw InputError(file + ": the demos have " + std::to_string(set.dim()) +
                     " dimensions, the model " + std::to_string(dim));
  }
  if (!opt.no_clean) {
    DemoCleanReport report;
    set = CleanDemos(set, DemoCleanOptions(), &report);
    std::cerr << file << ": " << report.num_glitches() << " glitches repaired, resting samples "
              << "trimmed (kgrasp demos clean shows the details)\n";
  }
  if (opt.frame == "end") {
    if (cds) {
      ToGraspFrameFromEnd(&set, 0.05);
    } else {
      ShiftToEndPoints(&set);
    }
  } else if (opt.frame != "file") {
    throw ArgumentError("--frame: expected end or file, got '" + opt.frame + "'");
  }
  return set.demos;
}

int Run(const Options& opt) {
  std::string error;
  if (!opt.eval.IsValid(&error)) throw ArgumentError(error);
  double to_mm = 0;
  if (opt.units == "m") {
    to_mm = 1000;
  } else if (opt.units == "mm") {
    to_mm = 1;
  } else {
    throw ArgumentError("--units: expected m or mm, got '" + opt.units + "'");
  }
  const BundleReader reader(opt.model);
  VectorField field;
  int dim = 0;
  bool cds = false;
  bool verified = true;
  std::string kind;
  if (reader.HasSection(kSedsSection)) {
    auto ds = std::make_shared<SedsDs>(ReadSedsModel(reader.Section(kSedsSection), false), false);
    verified = ds->model().verified;
    dim = ds->dim();
    kind = ds->model().kind;
    field = [ds](const Eigen::VectorXd& x) { return ds->Velocity(x); };
  } else if (reader.HasSection(kCdsSection)) {
    const CdsModel model = ReadCdsModel(reader.Section(kCdsSection), false);
    verified = model.verified;
    auto controller = std::make_shared<CdsController>(model);
    dim = 3;
    cds = true;
    kind = "cds";
    field = [controller](const Eigen::VectorXd& x) {
      const Eigen::Vector3d p = x.head<3>();
      const CdsReach reach = controller->Begin(p, Eigen::Quaterniond::Identity());
      return Eigen::VectorXd(controller->Step(reach, p).v_GE);
    };
  } else {
    throw InputError(opt.model + ": no learned dynamics (neither a /seds nor a /cds section)");
  }
  if (!verified) std::cerr << "warning: " << opt.model << " is marked UNVERIFIED\n";
  const std::vector<Demo> test = LoadDemos(opt.demos, opt, cds, dim);
  const std::vector<Demo> train =
      opt.train.empty() ? std::vector<Demo>() : LoadDemos(opt.train, opt, cds, dim);
  const DsEvaluation ev = EvaluateDs(field, test, train, opt.eval);

  std::printf("%s model %s on %zu test demos from %s\n", kind.c_str(), opt.model.c_str(),
              test.size(), opt.demos.c_str());
  std::printf("%-6s %12s %14s %9s %10s %10s %10s %5s\n", "demo", "vrmse_mm_s", "baseline_mm_s",
              "dtw_mm", "final_mm", "rollout_s", "demo_s", "conv");
  nlohmann::json per_demo = nlohmann::json::array();
  for (const auto& d : ev.demos) {
    std::printf("%-6d %12.1f %14.1f %9.1f %10.2f %10.3f %10.3f %5s\n", d.id, d.vrmse * to_mm,
                d.baseline_vrmse * to_mm, d.dtw * to_mm, d.final_distance * to_mm,
                d.rollout_seconds, d.demo_seconds, d.converged ? "yes" : "NO");
    per_demo.push_back({{"demo", d.id},
                        {"vrmse_mm_s", d.vrmse * to_mm},
                        {"baseline_vrmse_mm_s", d.baseline_vrmse * to_mm},
                        {"dtw_mm", d.dtw * to_mm},
                        {"final_distance_mm", d.final_distance * to_mm},
                        {"rollout_s", d.rollout_seconds},
                        {"demo_s", d.demo_seconds},
                        {"converged", d.converged}});
  }
  std::printf("velocity RMSE %.1f mm/s", ev.vrmse * to_mm);
  if (!train.empty()) {
    std::printf(" (kernel-regression floor %.1f mm/s, bandwidth %.1f mm: %+.1f %%)",
                ev.baseline_vrmse * to_mm, ev.baseline_bandwidth * to_mm,
                100 * (ev.vrmse / ev.baseline_vrmse - 1));
  }
  std::printf("\nmean DTW %.1f mm, final distance %.2f mm, duration ratio %.2f, converged %d/%d\n",
              ev.dtw * to_mm, ev.final_distance * to_mm, ev.duration_ratio,
              static_cast<int>(std::lround(ev.converged_fraction * ev.convergence_rollouts)),
              ev.convergence_rollouts);
  nlohmann::json j = {{"model", opt.model},
                      {"kind", kind},
                      {"verified", verified},
                      {"test_demos", opt.demos},
                      {"train_demos", opt.train},
                      {"vrmse_mm_s", ev.vrmse * to_mm},
                      {"dtw_mm", ev.dtw * to_mm},
                      {"final_distance_mm", ev.final_distance * to_mm},
                      {"duration_ratio", ev.duration_ratio},
                      {"converged_fraction", ev.converged_fraction},
                      {"convergence_rollouts", ev.convergence_rollouts},
                      {"demos", per_demo}};
  if (!train.empty()) {
    j["baseline_vrmse_mm_s"] = ev.baseline_vrmse * to_mm;
    j["baseline_bandwidth_mm"] = ev.baseline_bandwidth * to_mm;
  }
  if (!opt.json.empty()) {
    WriteFileAtomically(opt.json, j.dump(2) + "\n");
    std::printf("wrote %s\n", opt.json.c_str());
  }
  std::string png = opt.png;
  if (png.empty() && !opt.json.empty()) {
    png = std::filesystem::path(opt.json).replace_extension(".png").string();
  }
  if (!png.empty()) {
    ProjectionPlotOptions po;
    po.units = opt.units;
    po.title = std::filesystem::path(opt.model).stem().string() + " (" + kind +
               ") on the test demos: demonstrations against rollouts";
    WriteFileAtomically(png, ProjectionFigure(field, test, ev.rollouts, po).EncodePng());
    std::printf("wrote %s\n", png.c_str());
  }
  return 0;
}

const Registrar kReg(
    "ds evaluate",
    "Evaluate a learned SEDS or CDS model on held-out demos against the kernel-regression floor",
    [](CLI::App& app) -> RunFn {
      auto opt = std::make_shared<Options>();
      DsEvaluationOptions& e = opt->eval;
      app.add_option("model", opt->model, "model bundle (.h5) with /seds or /cds")->required();
      app.add_option("--demos", opt->demos, "test demos CSV")->required();
      app.add_option("--train", opt->train, "training demos CSV: adds the kernel-regression floor");
      app.add_option("--json", opt->json, "write the figures here");
      app.add_option("--png", opt->png, "three-projection picture (default: the JSON path .png)");
      app.add_option("--frame", opt->frame,
                     "end: each demo in its end-point frame (CDS: grasp frame from its end and "
                     "approach), file: as in the file")
          ->capture_default_str();
      app.add_option("--units", opt->units, "position units of the demos: m or mm")
          ->capture_default_str();
      app.add_flag("--no-clean", opt->no_clean, "use the recordings as they are");
      app.add_option("--dt", e.dt, "rollout step, s")->capture_default_str();
      app.add_option("--max-time", e.max_time, "rollout time limit, s")->capture_default_str();
      app.add_option("--starts", e.random_starts, "random starts of the convergence check")
          ->capture_default_str();
      return [opt] { return Run(*opt); };
    });

}  // namespace
}  // namespace kg::cli
