// kgrasp bench lasa: SEDS on the LASA handwriting benchmark, 30 shapes,
// figures against the stored SEDS results, JSON and a PNG grid.

#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/command_registry.h"
#include "cli/progress_line.h"
#include "bench/lasa/lasa_benchmark.h"
#include "learn/seds/seds_plot.h"
#include "runtime/common/atomic_file.h"
#include "runtime/common/error.h"
#include "viz/figure.h"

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

nlohmann::json SummaryJson(const LasaSummary& s, double total_s) {
  return {{"shapes", s.shapes},
          {"mean_rmse_train", s.mean_rmse_train},
          {"mean_rmse_test", s.mean_rmse_test},
          {"median_rmse_test", s.median_rmse_test},
          {"mean_edot_train", s.mean_edot_train},
          {"mean_edot_test", s.mean_edot_test},
          {"median_edot_test", s.median_edot_test},
          {"mean_dtw_test", s.mean_dtw_test},
          {"mean_k", s.mean_k},
          {"verified_fraction", s.verified_fraction},
          {"converged_fraction", s.converged_fraction},
          {"median_train_s", s.median_train_s},
          {"median_train_cpu_s", s.median_train_cpu_s},
          {"max_train_cpu_s", s.max_train_cpu_s},
          {"max_train_s", s.max_train_s},
          {"total_s", total_s}};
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

  std::map<std::string, std::map<std::string, double>> anchors;
  const auto anchor_file = std::filesystem::path(opt.data) / "anchors_seds.csv";
  if (std::filesystem::exists(anchor_file)) anchors = ReadLasaAnchors(anchor_file);

  std::printf("LASA benchmark: SEDS-%s, K %s, train demos 0-3, test 4-6, every 2nd sample\n",
              opt.objective.c_str(),
              opt.bic.empty() ? std::to_string(opt.k).c_str() : ("by BIC " + opt.bic).c_str());
  std::printf("%-17s %3s %8s %8s %7s %7s %9s %9s %7s %6s %5s | %6s %8s %7s\n", "shape", "K",
              "rmse_tr", "rmse_te", "edot_tr", "edot_te", "dtw_tr", "dtw_te", "train_s", "verif",
              "conv", "ref_K", "ref_rmse", "ref_edot");
  nlohmann::json shapes = nlohmann::json::array();
  for (const auto& r : res.shapes) {
    const auto a = anchors.find(r.name);
    const bool has = a != anchors.end();
    auto ref = [&](const char* key) { return has ? a->second.at(key) : std::nan(""); };
    std::printf(
        "%-17s %3d %8.3f %8.3f %7.4f %7.4f %9.1f %9.1f %7.3f %6s %3d/7 | %6.1f %8.3f %7.4f\n",
        r.name.c_str(), r.num_components, r.rmse_train, r.rmse_test, r.edot_train, r.edot_test,
        r.dtw_train, r.dtw_test, r.train_seconds, r.verified ? "yes" : "NO", r.starts_converged,
        ref("dsopt_seds_K_mean"), ref("dsopt_seds_rmse_test"), ref("dsopt_seds_edot_test"));
    nlohmann::json j = {{"name", r.name},
                        {"single_pattern", r.single_pattern},
                        {"K", r.num_components},
                        {"rmse_train", r.rmse_train},
                        {"rmse_test", r.rmse_test},
                        {"edot_train", r.edot_train},
                        {"edot_test", r.edot_test},
                        {"dtw_train", r.dtw_train},
                        {"dtw_test", r.dtw_test},
                        {"train_s", r.train_seconds},
                        {"train_cpu_s", r.summary.cpu_seconds},
                        {"em_s", r.summary.em_seconds},
                        {"lbfgs_s", r.summary.optimisation_seconds},
                        {"evaluations", r.summary.evaluations},
                        {"termination", r.summary.termination},
                        {"verified", r.verified},
                        {"starts_converged", r.starts_converged},
                        {"max_final_distance", r.max_final_distance}};
    if (has) j["anchor"] = a->second;
    if (!r.verified) j["verification"] = r.verification_text;
    shapes.push_back(j);
  }
  for (const auto& r : res.shapes) {
    if (!r.verified)
      std::printf("\n%s failed verification:\n%s", r.name.c_str(), r.verification_text.c_str());
  }
  const LasaSummary& s = res.single_pattern;
  double ref_rmse_tr = 0, ref_rmse = 0, ref_edot = 0, py_rmse = 0;
  int nref = 0;
  for (const auto& r : res.shapes) {
    const auto a = anchors.find(r.name);
    if (!r.single_pattern || a == anchors.end()) continue;
    ref_rmse_tr += a->second.at("dsopt_seds_rmse_train");
    ref_rmse += a->second.at("dsopt_seds_rmse_test");
    ref_edot += a->second.at("dsopt_seds_edot_test");
    py_rmse += a->second.at("pyref_K5_rmse_test");
    ++nref;
  }
  std::printf(
      "\nOver the %d single-pattern shapes            this run   stored SEDS (ds-opt)   Python "
      "K=5\n",
      s.shapes);
  if (nref > 0) {
    std::printf("  mean velocity RMSE, train             %8.3f   %8.3f\n", s.mean_rmse_train,
                ref_rmse_tr / nref);
    std::printf("  mean velocity RMSE, test              %8.3f   %8.3f               %8.3f\n",
                s.mean_rmse_test, ref_rmse / nref, py_rmse / nref);
    std::printf("  mean edot, test                       %8.4f   %8.4f\n", s.mean_edot_test,
                ref_edot / nref);
  } else {
    std::printf(
        "  mean velocity RMSE train/test %.3f / %.3f, mean edot test %.4f (no anchors file)\n",
        s.mean_rmse_train, s.mean_rmse_test, s.mean_edot_test);
  }
  std::printf("  median RMSE test %.3f, median edot test %.4f, mean K %.2f, mean DTW test %.1f\n",
              s.median_rmse_test, s.median_edot_test, s.mean_k, s.mean_dtw_test);
  std::printf("  verified %.0f%%, demo-start rollouts within %.2g of the target %.0f%%\n",
              100 * s.verified_fraction, bo.convergence_tolerance, 100 * s.converged_fraction);
  std::printf(
      "All %d shapes: verified %.0f%%, converged %.0f%%; training per shape: median %.3f s, max "
      "%.3f s wall (CPU median %.3f s, max %.3f s); benchmark wall time %.1f s (%d threads)\n",
      res.all.shapes, 100 * res.all.verified_fraction, 100 * res.all.converged_fraction,
      res.all.median_train_s, res.all.max_train_s, res.all.median_train_cpu_s,
      res.all.max_train_cpu_s, res.total_seconds, bo.threads);

  if (!opt.json.empty()) {
    nlohmann::json j;
    j["summary"] = SummaryJson(s, res.total_seconds);
    j["summary"]["median_train_s"] = res.all.median_train_s;
    j["summary"]["max_train_s"] = res.all.max_train_s;
    j["summary"]["median_train_cpu_s"] = res.all.median_train_cpu_s;
    j["summary"]["max_train_cpu_s"] = res.all.max_train_cpu_s;
    j["summary"]["all_shapes"] = SummaryJson(res.all, res.total_seconds);
    j["summary"]["threads"] = bo.threads;
    j["summary"]["objective"] = opt.objective;
    j["shapes"] = shapes;
    WriteFileAtomically(opt.json, j.dump(2) + "\n");
    std::printf("wrote %s\n", opt.json.c_str());
  }
  std::string png = opt.png;
  if (png.empty() && !opt.json.empty())
    png = std::filesystem::path(opt.json).replace_extension(".png").string();
  if (!png.empty()) {
    const int cols = 6;
    const int rows = static_cast<int>((res.shapes.size() + cols - 1) / cols);
    viz::Figure fig(cols * 300, rows * 300, rows, cols);
    fig.SetTitle("SEDS on LASA: streamlines (blue) and demonstrations (black)");
    for (size_t i = 0; i < res.shapes.size(); ++i) {
      const auto& r = res.shapes[i];
      SedsPlotOptions po;
      po.seeds_per_side = 10;
      po.title = r.name + " (K=" + std::to_string(r.num_components) + ")";
      PlotSedsModel(fig.panel(static_cast<int>(i) / cols, static_cast<int>(i) % cols),
                    SedsDs(r.model), r.demos, po);
    }
    WriteFileAtomically(png, fig.EncodePng());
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
