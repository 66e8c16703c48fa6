// kgrasp learn seds: clean a demonstration CSV, learn a stable dynamical
// system (SEDS, or LPV-DS with --method lpv) from it, verify it, and write it as a model bundle
// with a PNG of its streamlines. A model failing verification is not written (exit 1) unless
// --allow-unverified, which writes it marked unverified.

#include <sys/resource.h>

#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/command_registry.h"
#include "cli/progress_line.h"
#include "learn/demos_io/demo_clean.h"
#include "learn/demos_io/demo_csv.h"
#include "learn/demos_io/demo_frames.h"
#include "learn/lpvds/lpvds_learner.h"
#include "learn/seds/ds_projection_plot.h"
#include "learn/seds/seds_learner.h"
#include "learn/seds/seds_plot.h"
#include "runtime/bundle/bundle_sections.h"
#include "runtime/bundle/bundle_writer.h"
#include "runtime/common/atomic_file.h"
#include "runtime/common/error.h"
#include "runtime/common/hash.h"
#include "runtime/dynamics/ds_rollout.h"
#include "runtime/dynamics/stability_verification.h"

namespace kg::cli {
namespace {

struct Options {
  std::string demos;
  std::string out;
  std::string png;
  int k = 0;
  std::string k_range = "1:8";
  std::string objective = "mse";
  std::string method = "seds";
  std::string clustering = "direction,velocity";
  std::string cv_score = "floor";
  bool fixed_gating = false;
  std::string lyapunov = "learned";
  std::string target;
  std::string subsample = "arc";
  std::string resample = "none";
  std::string units = "m";
  bool no_clean = false;
  bool allow_unverified = false;
  SedsOptions seds;
  DemoCleanOptions clean;
  VerificationOptions verification;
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

double PeakMemoryMb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

// A learned model with its learner's report (summary and cross-validation).
struct LearnedDs {
  SedsModel model;
  int num_components = 0;
  int points_per_demo = 0;
  std::string report;
  bool optimize_gating = false;
};

LearnedDs LearnSedsDs(const Options& opt, const DemoSet& set, const Eigen::VectorXd& target) {
  const SedsResult r = LearnSeds(set.demos, target, opt.seds);
  std::ostringstream out;
  out << r.summary.BriefReport() << "\n";
  if (!r.summary.cv_k.empty()) {
    out << "cross-validation (K, gating: held-out velocity RMSE"
        << (r.summary.cv_dtw.empty() ? "" : ", DTW") << "):\n";
    for (size_t i = 0; i < r.summary.cv_k.size(); ++i) {
      out << "  K=" << r.summary.cv_k[i] << " "
          << (r.summary.cv_optimize_gating[i] ? "optimised" : "fixed") << "  "
          << r.summary.cv_rmse[i];
      if (!r.summary.cv_dtw.empty()) out << "  " << r.summary.cv_dtw[i];
      out << "\n";
    }
    if (r.summary.cv_floor > 0) out << "  kernel-regression floor " << r.summary.cv_floor << "\n";
  }
  return {r.model, r.summary.num_components, r.summary.points_per_demo, out.str(),
          r.summary.optimize_gating};
}

LearnedDs LearnLpv(const Options& opt, const DemoSet& set, const Eigen::VectorXd& target) {
  LpvDsOptions lo;
  lo.seds = opt.seds;
  lo.clusterings.clear();
  std::stringstream list(opt.clustering);
  for (std::string cell; std::getline(list, cell, ',');) {
    lo.clusterings.push_back(ParseLpvDsClustering(cell));
  }
  lo.learn_lyapunov = opt.lyapunov == "learned";
  std::string error;
  if (!lo.IsValid(&error)) throw ArgumentError(error);
  const LpvDsResult r = LearnLpvDs(set.demos, target, lo);
  std::ostringstream out;
  out.precision(4);
  out << r.summary.BriefReport() << "\n";
  if (!r.summary.cv_k.empty()) {
    out << "cross-validation (K, clustering: held-out velocity RMSE"
        << (r.summary.cv_dtw.empty() ? "" : ", DTW") << "):\n";
    for (size_t i = 0; i < r.summary.cv_k.size(); ++i) {
      out << "  K=" << r.summary.cv_k[i] << " " << ToString(r.summary.cv_clustering[i]) << "  "
          << r.summary.cv_rmse[i];
      if (!r.summary.cv_dtw.empty()) out << "  " << r.summary.cv_dtw[i];
      out << "\n";
    }
    if (r.summary.cv_floor > 0) out << "  kernel-regression floor " << r.summary.cv_floor << "\n";
  }
  return {r.model, r.summary.num_components, r.summary.points_per_demo, out.str(), false};
}

int Run(Options opt) {
  SedsOptions& so = opt.seds;

  so.num_components = opt.k;
  if (opt.k == 0 && std::sscanf(opt.k_range.c_str(), "%d:%d", &so.k_min, &so.k_max) != 2) {
    throw ArgumentError("--k-range: expected KMIN:KMAX, got '" + opt.k_range + "'");
  }
  if (opt.objective == "likelihood") {
    so.objective = SedsObjective::kLikelihood;
  } else if (opt.objective != "mse") {
    throw ArgumentError("--objective: expected mse or likelihood, got '" + opt.objective + "'");
  }
  so.subsample.mode = ParseSubsampleMode(opt.subsample);
  so.cv.score = ParseDsCvScore(opt.cv_score);
  if (so.optimize_gating && opt.fixed_gating) {
    throw ArgumentError("--optimize-gating and --fixed-gating exclude each other");
  }
  so.cv_gating = opt.k == 0 && !so.optimize_gating && !opt.fixed_gating;
  opt.clean.resample = ParseResampleMode(opt.resample);
  std::string error;
  if (!so.IsValid(&error)) throw ArgumentError(error);
  if (!opt.clean.IsValid(&error)) throw ArgumentError(error);
  if (!opt.verification.IsValid(&error)) throw ArgumentError(error);

  // The model lives in each demo's end-point frame (x* = 0) or, with
  // --target, in the file's frame with x* = target, which every demo must
  // end at.
  DemoCsvOptions csv;
  csv.target_frame = TargetFrame::kNone;
  DemoSet set = ReadDemoCsv(opt.demos, csv);
  std::cerr << "learn seds: " << set.demos.size() << " demos of dimension " << set.dim() << " from "
            << opt.demos << (set.velocities_from_file ? "" : " (velocities differentiated)")
            << "\n";
  if (!opt.no_clean) {
    DemoCleanReport report;
    set = CleanDemos(set, opt.clean, &report);
    std::cout << report.Text();
  }
  Eigen::VectorXd target = Eigen::VectorXd::Zero(set.dim());
  if (!opt.target.empty()) {
    const std::vector<double> t = ParseList(opt.target, "--target");
    if (static_cast<int>(t.size()) != set.dim()) {
      throw ArgumentError("--target has " + std::to_string(t.size()) + " values, the demos have " +
                          std::to_string(set.dim()) + " dimensions");
    }
    target = Eigen::Map<const Eigen::VectorXd>(t.data(), static_cast<int>(t.size()));
    CheckDemosEndAt(set, target, 0.05);
  } else {
    ShiftToEndPoints(&set);
  }
  ProgressLine progress;
  so.progress = [&](const std::string& stage) { progress.Update("learn seds: " + stage); };
  LearnedDs res = opt.method == "lpv" ? LearnLpv(opt, set, target) : LearnSedsDs(opt, set, target);
  progress.Finish();
  const VerificationReport report = VerifyStability(res.model, opt.verification);
  std::cout << res.report;
  std::printf("peak memory %.1f MB\n", PeakMemoryMb());
  std::cout << "stability margin " << res.model.margin << " 1/s; verification:\n" << report.Text();
  if (!report.passed() && !opt.allow_unverified) {
    throw InputError(opt.demos + ": the learned model failed verification, not written (" +
                     opt.out + "); --allow-unverified writes it marked unverified");
  }
  res.model.verified = report.passed();

  BundleMeta meta;
  meta.name = std::filesystem::path(opt.demos).stem().string();
  meta.seed = static_cast<std::int64_t>(so.seed);
  meta.source_hash = HashFile(opt.demos);
  meta.build_params = nlohmann::json{{"command", "learn seds"},
                                     {"method", opt.method},
                                     {"demos", opt.demos},
                                     {"K", res.num_components},
                                     {"k_range", opt.k == 0 ? opt.k_range : ""},
                                     {"objective", opt.objective},
                                     {"optimize_gating", res.optimize_gating},
                                     {"cv_score", opt.k == 0 ? opt.cv_score : ""},
                                     {"relative_margin", so.relative_margin},
                                     {"points_per_demo", res.points_per_demo},
                                     {"subsample", opt.subsample},
                                     {"cleaned", !opt.no_clean},
                                     {"verified", res.model.verified},
                                     {"target", opt.target.empty() ? "last sample" : opt.target}}
                          .dump();
  BundleWriter writer(opt.out, meta);
  h5::Group g = writer.CreateSection(kSedsSection);
  WriteSedsModel(g, res.model);
  writer.Commit();
  std::cout << "wrote " << opt.out << " (section /seds, kind " << res.model.kind
            << (res.model.verified ? "" : ", UNVERIFIED") << ")\n";
  const std::string png =
      opt.png.empty() ? std::filesystem::path(opt.out).replace_extension(".png").string() : opt.png;
  const std::string title = meta.name + (opt.method == "lpv" ? ": LPV-DS (K = " : ": SEDS (K = ") +
                            std::to_string(res.num_components) + ")";
  auto ds = std::make_shared<const SedsDs>(res.model, false);
  if (set.dim() >= 3) {
    // Three projections with streamlines on the slices through the demos.
    std::vector<Eigen::MatrixXd> rollouts;
    for (const Demo& d : set.demos) {
      rollouts.push_back(RolloutDs(*ds, d.x.col(0), RolloutOptions()).positions);
    }
    ProjectionPlotOptions po;
    po.title = title + ": demonstrations against rollouts";
    po.units = opt.units;
    const VectorField field = [ds](const Eigen::VectorXd& x) { return ds->Velocity(x); };
    WriteFileAtomically(png, ProjectionFigure(field, set.demos, rollouts, po).EncodePng());
  } else {
    SedsPlotOptions po;
    po.title = title;
    WriteFileAtomically(png, SedsModelFigure(*ds, set.demos, po).EncodePng());
  }
  std::cout << "wrote " << png << "\n";
  return 0;
}

const Registrar kReg(
    "learn seds",
    "Clean a demonstration CSV and learn a verified, globally stable dynamical system (SEDS)",
    [](CLI::App& app) -> RunFn {
      auto opt = std::make_shared<Options>();
      SedsOptions& s = opt->seds;
      DemoCleanOptions& c = opt->clean;
      app.add_option("--demos", opt->demos, "CSV demo,t,x,y[,z],[vx,vy[,vz]]")->required();
      app.add_option("-o,--out", opt->out, "model bundle to write (.h5)")->required();
      app.add_option("--png", opt->png, "streamline picture (default: the model path .png)");
      app.add_option("--units", opt->units, "position unit of the picture's axes")
          ->capture_default_str();
      app.add_option("-K", opt->k, "number of Gaussians (default: by cross-validation)");
      app.add_option("--k-range", opt->k_range, "K range KMIN:KMAX for the cross-validation")
          ->capture_default_str();
      app.add_option("--cv-folds", s.cv_folds, "cross-validation folds of whole demos")
          ->capture_default_str();
      app.add_option("--objective", opt->objective, "mse or likelihood")->capture_default_str();
      app.add_option("--method", opt->method,
                     "seds (Khansari-Zadeh & Billard 2011) or lpv (LPV-DS: learned Lyapunov "
                     "matrix, direction-aware GMM; Figueroa & Billard 2018)")
          ->check(CLI::IsMember({"seds", "lpv"}))
          ->capture_default_str();
      app.add_option("--clustering", opt->clustering,
                     "lpv: candidate GMM features (position, direction, velocity), chosen by "
                     "cross-validation (one value: fixed)")
          ->check(CLI::Validator(
              [](std::string& text) {
                std::stringstream list(text);
                for (std::string cell; std::getline(list, cell, ',');) {
                  if (cell != "position" && cell != "direction" && cell != "velocity") {
                    return "'" + cell + "' is not position, direction or velocity";
                  }
                }
                return std::string();
              },
              "LIST"))
          ->capture_default_str();
      app.add_option("--cv-score", opt->cv_score,
                     "cross-validation score: velocity (held-out RMSE), rollout (held-out RMSE and "
                     "rollout DTW) or floor (lowest held-out DTW among the candidates within "
                     "--floor-tolerance of the held-out kernel-regression floor)")
          ->check(CLI::IsMember({"velocity", "rollout", "floor"}))
          ->capture_default_str();
      app.add_option("--floor-tolerance", s.cv.floor_tolerance,
                     "--cv-score floor: held-out velocity RMSE allowed above the floor (fraction)")
          ->capture_default_str();
      app.add_option("--lyapunov", opt->lyapunov, "lpv: learned (P from the demos) or identity")
          ->check(CLI::IsMember({"learned", "identity"}))
          ->capture_default_str();
      app.add_option("--target", opt->target,
                     "attractor x,y,... in the file's frame (default: each demo's last sample)");
      app.add_flag("--optimize-gating", s.optimize_gating,
                   "also optimise the gating means and covariances (original SEDS; default with "
                   "K by cross-validation: chosen by it, otherwise fixed)");
      app.add_flag("--fixed-gating", opt->fixed_gating,
                   "keep the gating at its EM estimate (default with -K)");
      app.add_option("--speed-weighting", s.speed_weighting,
                     "MSE weight (1 + s^2) / (|xdot|^2 / rms^2 + s^2) of a point (0: all 1)")
          ->capture_default_str();
      app.add_option("--margin", s.relative_margin, "stability margin, x the data's rate scale")
          ->capture_default_str();
      app.add_option("--seed", s.seed, "seed of the EM initialisation")->capture_default_str();
      app.add_option("--points-per-demo", s.subsample.points_per_demo,
                     "training points taken from every demo (0: 100, fewer beyond 200 demos)")
          ->capture_default_str();
      app.add_option("--subsample", opt->subsample, "spread them by time or arc (length)")
          ->capture_default_str();
      app.add_option("--max-evaluations", s.max_evaluations, "L-BFGS evaluation limit per fit")
          ->capture_default_str();
      app.add_option("--max-seconds", s.max_seconds, "L-BFGS time limit per fit, s (0: none)")
          ->capture_default_str();
      app.add_option("--tolerance", s.relative_tolerance, "L-BFGS relative tolerance")
          ->capture_default_str();
      app.add_flag("--no-clean", opt->no_clean, "learn from the recordings as they are");
      app.add_option("--smooth", c.smooth_half_window,
                     "Savitzky-Golay half window in samples (0: none)")
          ->capture_default_str();
      app.add_option("--resample", opt->resample, "none, time or arc")->capture_default_str();
      app.add_option("--resample-step", c.resample_step, "s (time) or position units (arc)");
      app.add_option("--max-time", opt->verification.max_time,
                     "verification: rollout time limit, s")
          ->capture_default_str();
      app.add_flag(
          "--allow-unverified", opt->allow_unverified,
          "write a model failing verification, marked unverified (the runtime refuses it)");
      return [opt] { return Run(*opt); };
    });

}  // namespace
}  // namespace kg::cli
