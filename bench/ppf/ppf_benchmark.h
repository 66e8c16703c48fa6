#pragma once
// `kgrasp bench ppf`: the paper's Fig. 6 experiment and a side-by-side
// comparison. Scenes: each benchmark object (bench_objects.h) at random
// poses on the table, rendered by the simulated Xtion at several noise
// levels, segmented, with up to 30% of the object's cluster cut away.
// Methods, in one process on the same prepared scene surflets:
//   symmetric  our detector with the symmetry-pruned model (Drost-mode model
//              for objects without symmetry: there is nothing to prune);
//   drost      our detector with the full model (Drost et al.);
//   opencv     OpenCV surface_matching PPF3DDetector + its ICP;
//   pcl        PCL PPFRegistration.
// The baselines run on a subset (the reference noise level, a few scenes per
// object); the ratios against them are taken on exactly that subset. A
// sweep over the scene size |S| (at |Rs| = 5%) times the two modes of our
// detector in the paper's regime.

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench/ppf/open_set.h"
#include "learn/ppf/ppf_model_builder.h"
#include "runtime/ppf/detector.h"

namespace kg {

struct PpfBenchOptions {
  std::vector<std::string> objects;                              // empty: every benchmark object
  std::vector<double> noise_levels = {0.0, 0.5, 1.0, 2.0, 3.0};  // x the Xtion noise model
  double reference_noise = 1.0;  // the "Xtion-like" level of the headline figures (must be listed)
  int scenes_per_level = 10;     // per object and noise level
  double max_occlusion = 0.3;    // cut fraction drawn from [0, max_occlusion]
  int baseline_scenes = 1;       // per object at the reference level for OpenCV and PCL (0: none;
                                 // OpenCV needs about a second per scene)
  bool run_opencv = true;
  bool run_pcl = true;
  std::vector<int> size_sweep = {500, 1000, 2000,
                                 5000};  // |S| budgets of the timing sweep (empty: none)
  int sweep_scenes = 3;                  // per symmetric object at the reference level
  int sweep_resolution_scale =
      2;                     // the sweep's scenes are rendered at this x 640 x 480 (same view and
                             // noise) so that one object gives |S| ~ 5000; OpenCV and PCL join the
                             // sweep at its largest budget on the first baseline_scenes scenes
  std::uint32_t seed = 1;    // scenes (each gets seed + index) and model sampling
  int open_set_scenes = 5;   // per object, known and unknown, for each of our two modes (0: none)
  PpfBuildOptions build;     // model building (mode is set per method)
  DetectorOptions detector;  // our detector, both modes
  bool IsValid(std::string* error) const;
};

// One method on one scene.
struct PpfBenchRecord {
  std::string object, method;
  bool symmetric = false;  // the object is symmetric about z
  double noise = 0, occlusion = 0;
  int scene = 0;  // scene index within (object, noise)
  bool baseline_subset = false;
  bool segmented = false;  // segmentation separated the object
  int scene_points = 0;    // |S|
  bool found = false;      // the method returned a pose
  bool recognised = false;
  double axis_deg = 0, translation_mm = 0, add_mm = 0;
  double total_ms = 0, vote_ms = 0, cluster_ms = 0, refine_ms = 0;  // CPU time of one detection
};

// One row of the |S| sweep.
struct PpfSweepRecord {
  std::string object, method;
  int scene = 0;  // scene index within (object, reference noise)
  int budget = 0, scene_points = 0, reference_points = 0;
  std::int64_t pairs = 0;  // scene pairs formed (our detector)
  std::int64_t votes = 0;  // model entries visited, i.e. votes cast (our detector)
  double total_ms = 0, vote_ms = 0, cluster_ms = 0, refine_ms = 0;
  bool recognised = false;
};

// Model statistics per object and mode.
struct PpfBenchModel {
  std::string object, mode;
  PpfBuildSummary summary;
};

struct PpfBenchResult {
  PpfBenchOptions options;
  std::vector<PpfBenchModel> models;
  std::vector<PpfBenchRecord> records;
  std::vector<PpfSweepRecord> sweep;
  std::vector<std::pair<std::string, std::int64_t>>
      baseline_pairs;  // method -> model pairs it stores (all objects)
  // An example for the overlay figure: depth image (480 x 640, metres, NaN
  // where no return) and the model surflets projected at the estimate (pixels).
  Eigen::MatrixXf example_depth;
  std::vector<double> example_u, example_v;
  std::string example_caption;
  // Open-set recognition per method of ours (open_set.h): the benchmark's
  // objects with that method's models, against the unknown variants.
  std::vector<std::pair<std::string, OpenSetResult>> open_set;
  double seconds = 0;  // wall clock of the whole run
};

// Progress messages ("mug noise 1.0: scene 3/10") for a stderr line.
using PpfBenchProgress = std::function<void(const std::string&)>;

// Runs the benchmark. Throws kg::ArgumentError for invalid options or an
// unknown object name.
PpfBenchResult RunPpfBenchmark(const PpfBenchOptions& options,
                               const PpfBenchProgress& progress = nullptr);

// The JSON report: options, models, per-method `summary` (method,
// recognition_rate, median_ms, pairs_stored, pairs_discarded_fraction, and
// for our methods unknown_correct_rate and wrong_name_rate at the runtime's
// verification threshold, ...),
// per-noise rows (Fig. 6), the sweep, ratios and every record.
nlohmann::json PpfBenchJson(const PpfBenchResult& result);

// Human-readable summary lines (what the CLI prints).
std::vector<std::string> PpfBenchReport(const PpfBenchResult& result);

// Fig. 6 (recognition and time against noise), the |S| sweep and the
// example overlay, as one PNG. Throws kg::InputError naming the file.
void SavePpfBenchFigure(const PpfBenchResult& result, const std::string& png_path);

}  // namespace kg
