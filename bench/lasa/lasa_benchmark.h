#pragma once
// The LASA handwriting benchmark (../shared/data/lasa, see its README): per
// shape, SEDS is trained on demos 0-3 and tested on demos 4-6, using every
// 2nd sample; figures are velocity RMSE and edot (train and test), the DTW
// distance of rollouts from the 20th subsampled point (Euler, dt 0.01 s, at
// most 3000 steps), training seconds, the stability verification and whether
// rollouts from all 7 demo starts end near the target. The dataset's licence
// forbids copying it: it is read in place.

#include <filesystem>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "learn/demos_io/demo_set.h"
#include "learn/lpvds/lpvds_learner.h"
#include "learn/seds/seds_learner.h"
#include "runtime/dynamics/stability_verification.h"
#include "viz/figure.h"

namespace kg {

// The benchmark's learner settings: K = 10, 125 points per training demo
// uniform in time (every 4th of the 500 samples kept per demo, as the global
// stride of 500 points in all did before), at most 600 L-BFGS evaluations.
SedsOptions LasaBenchSedsOptions();

struct LasaBenchmarkOptions {
  std::filesystem::path data_dir;             // folder with the 30 <Shape>.csv files
  SedsOptions seds = LasaBenchSedsOptions();  // learner settings
  // true: learn LPV-DS instead of SEDS, with `seds` as lpvds.seds (K, points,
  // L-BFGS limits) and lpvds's own choices (clustering, Lyapunov matrix).
  bool lpv = false;
  LpvDsOptions lpvds;
  std::vector<std::string> shapes;     // shape names to run; empty: every *.csv but anchors
  int threads = 2;                     // shapes trained concurrently (>= 1)
  double convergence_tolerance = 0.1;  // dataset units: a demo-start rollout must end this close
  double rollout_max_time = 100.0;     // s, limit of the convergence rollouts (dt 0.01 s)
  VerificationOptions verification;    // checks (a)-(d) per model
  bool compute_dtw = true;             // the DTW figures (the slowest part of the evaluation)

  bool IsValid(std::string* error) const;
};

struct LasaShapeResult {
  std::string name;
  bool single_pattern = true;  // false for the Multi_Models_* shapes
  int num_components = 0;
  double rmse_train = 0, rmse_test = 0;  // dataset units / s
  double edot_train = 0, edot_test = 0;
  double dtw_train = 0, dtw_test = 0;  // mean over the demos of each set
  double train_seconds = 0;            // wall time of LearnSeds (EM, BIC, L-BFGS)
  bool verified = false;               // checks (a)-(d) passed
  int starts_converged = 0;            // of the 7 demo starts
  double max_final_distance = 0;       // dataset units, worst of the 7 demo-start rollouts
  SedsSummary summary;
  SedsModel model;
  std::vector<Demo> demos;  // all 7, for pictures
  std::string verification_text;
};

struct LasaSummary {
  int shapes = 0;
  double mean_rmse_train = 0, mean_rmse_test = 0, median_rmse_test = 0;
  double mean_edot_train = 0, mean_edot_test = 0, median_edot_test = 0;
  double mean_dtw_test = 0;
  double mean_k = 0;
  double verified_fraction = 0;                // models passing (a)-(d)
  double converged_fraction = 0;               // demo-start rollouts ending within the tolerance
  double median_train_s = 0, max_train_s = 0;  // wall time per shape
  double median_train_cpu_s = 0, max_train_cpu_s = 0;  // CPU time of the training thread
};

// anchors_seds.csv: shape -> column -> value.
using LasaAnchors = std::map<std::string, std::map<std::string, double>>;

struct LasaBenchmarkResult {
  LasaBenchmarkOptions options;         // as run
  std::vector<LasaShapeResult> shapes;  // in the order of the shape names
  LasaSummary single_pattern;           // over the single-pattern shapes
  LasaSummary all;                      // over every shape run
  LasaAnchors anchors;                  // the stored SEDS results (data_dir/anchors_seds.csv), or
                                        // empty when the folder has no such file
  double total_seconds = 0;             // wall time of the whole run
};

// progress(done, total, name) is called after each shape (from worker threads,
// serialised). Throws kg::ArgumentError for invalid options, kg::InputError
// for a missing folder or bad files.
LasaBenchmarkResult RunLasaBenchmark(
    const LasaBenchmarkOptions& options,
    const std::function<void(int, int, const std::string&)>& progress = nullptr);

// {"summary": {the single-pattern figures, with the training times of every
// shape, "all_shapes": {the figures over every shape}, threads, objective},
// "shapes": [{name, K, rmse_*, edot_*, dtw_*, train_s, verified, ...,
// "anchor" when stored, "verification" when it failed}]}.
nlohmann::json LasaBenchJson(const LasaBenchmarkResult& result);

// The lines the CLI prints: a header, a row per shape against the stored
// SEDS results, the verification of every model that failed, and the
// summaries against the stored and the Python reference figures.
std::vector<std::string> LasaBenchReport(const LasaBenchmarkResult& result);

// A grid of 6 columns, 300 x 300 pixels per shape: each learned model's
// streamlines with its 7 demonstrations.
viz::Figure LasaBenchFigure(const LasaBenchmarkResult& result);

LasaSummary Summarise(const std::vector<const LasaShapeResult*>& shapes);

// Reads an anchors_seds.csv file (header "shape,<column>,...", one row per
// shape). Throws kg::InputError naming the file and line.
LasaAnchors ReadLasaAnchors(const std::filesystem::path& file);

}  // namespace kg
