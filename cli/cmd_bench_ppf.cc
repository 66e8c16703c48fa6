// kgrasp bench ppf --json FILE [--png FILE]: the paper's Fig. 6 (recognition
// and time against noise, symmetric mode vs Drost mode) on camera-rendered
// table-top scenes, with OpenCV surface_matching and PCL PPFRegistration run
// on the same scenes, and a sweep over the scene size |S|.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "bench/ppf/ppf_benchmark.h"
#include "cli/command_registry.h"
#include "cli/progress_line.h"
#include "runtime/common/atomic_file.h"
#include "runtime/common/error.h"

namespace kg::cli {
namespace {

struct Options {
  std::string json;
  std::string png;
  std::vector<std::string> objects;
  std::vector<double> noise;
  std::vector<int> sweep;
  int scenes = PpfBenchOptions().scenes_per_level;
  int baseline_scenes = PpfBenchOptions().baseline_scenes;
  int sweep_scenes = PpfBenchOptions().sweep_scenes;
  double max_occlusion = PpfBenchOptions().max_occlusion;
  bool no_opencv = false;
  bool no_pcl = false;
  bool quick = false;
  double d_th_rel = PpfBuildOptions().d_th_rel;
  double alpha_th_deg = PpfBuildOptions().alpha_th * 180.0 / M_PI;
  double sampling_step_rel = PpfBuildOptions().sampling_step_rel;
  std::uint32_t seed = PpfBenchOptions().seed;
  int open_set_scenes = PpfBenchOptions().open_set_scenes;
  double spread_margin = PpfVoteOptions().spread_margin;
  bool spread_alpha = PpfVoteOptions().spread_alpha;
  double scene_sampling_rel = DetectorOptions().scene_sampling_rel;
  int min_points = ScenePrepOptions().min_points;
  double reference_fraction = PpfVoteOptions().reference_fraction;
  int max_references = PpfVoteOptions().max_references;
};

int Run(const Options& opt) {
  PpfBenchOptions bo;
  bo.objects = opt.objects;
  if (!opt.noise.empty()) bo.noise_levels = opt.noise;
  if (!opt.sweep.empty()) bo.size_sweep = opt.sweep;
  bo.scenes_per_level = opt.scenes;
  bo.baseline_scenes = opt.baseline_scenes;
  bo.sweep_scenes = opt.sweep_scenes;
  bo.max_occlusion = opt.max_occlusion;
  bo.run_opencv = !opt.no_opencv;
  bo.run_pcl = !opt.no_pcl;
  bo.seed = opt.seed;
  bo.open_set_scenes = opt.open_set_scenes;
  bo.build.d_th_rel = opt.d_th_rel;
  bo.build.alpha_th = opt.alpha_th_deg * M_PI / 180.0;
  bo.build.sampling_step_rel = opt.sampling_step_rel;
  bo.detector.vote.spread_margin = opt.spread_margin;
  bo.detector.vote.spread_alpha = opt.spread_alpha;
  bo.detector.scene_sampling_rel = opt.scene_sampling_rel;
  bo.detector.scene.min_points = opt.min_points;
  bo.detector.vote.reference_fraction = opt.reference_fraction;
  bo.detector.vote.max_references = opt.max_references;
  if (opt.quick) {
    bo.noise_levels = {0.0, 1.0, 2.0};
    bo.scenes_per_level = std::min(bo.scenes_per_level, 3);
    bo.baseline_scenes = std::min(bo.baseline_scenes, 1);
    bo.sweep_scenes = std::min(bo.sweep_scenes, 1);
    bo.size_sweep = {1000, 5000};
  }
  std::string why;
  if (!bo.IsValid(&why)) throw ArgumentError("bench ppf: " + why);
  const std::filesystem::path json_path = opt.json;
  const std::filesystem::path png_path =
      opt.png.empty() ? json_path.parent_path() / (json_path.stem().string() + ".png")
                      : std::filesystem::path(opt.png);
  for (const auto& p : {json_path, png_path}) {
    const auto dir = p.has_parent_path() ? p.parent_path() : std::filesystem::path(".");
    if (!std::filesystem::is_directory(dir))
      throw InputError(p.string() + ": folder '" + dir.string() + "' does not exist");
  }
  ProgressLine progress;
  const PpfBenchResult result =
      RunPpfBenchmark(bo, [&](const std::string& s) { progress.Update(s); });
  progress.Finish();
  for (const std::string& line : PpfBenchReport(result)) std::printf("%s\n", line.c_str());
  WriteFileAtomically(json_path, PpfBenchJson(result).dump(2) + "\n");
  SavePpfBenchFigure(result, png_path.string());
  std::printf("wrote %s and %s (%.0f s)\n", json_path.string().c_str(), png_path.string().c_str(),
              result.seconds);
  return 0;
}

const Registrar kReg(
    "bench ppf",
    "PPF pose detection: symmetric mode vs Drost mode vs OpenCV and PCL on simulated Xtion scenes "
    "(paper Fig. 6)",
    [](CLI::App& app) -> RunFn {
      auto opt = std::make_shared<Options>();
      app.add_option("--json", opt->json, "JSON report to write")->required();
      app.add_option("--png", opt->png, "figure to write (default: next to the JSON, .png)");
      app.add_option("--objects", opt->objects,
                     "objects (default: the shipped kitchenware and l_block)")
          ->delimiter(',');
      app.add_option("--noise", opt->noise, "noise levels, x the Xtion model (default 0,0.5,1,2,3)")
          ->delimiter(',');
      app.add_option("--scenes", opt->scenes, "scenes per object and noise level")
          ->check(CLI::PositiveNumber);
      app.add_option("--baseline-scenes", opt->baseline_scenes,
                     "scenes per object at the reference noise for OpenCV and PCL (0: none)")
          ->check(CLI::NonNegativeNumber);
      app.add_option("--sweep", opt->sweep,
                     "|S| budgets of the timing sweep (default 500,1000,2000,5000)")
          ->delimiter(',');
      app.add_option("--sweep-scenes", opt->sweep_scenes,
                     "scenes per symmetric object in the sweep")
          ->check(CLI::NonNegativeNumber);
      app.add_option("--max-occlusion", opt->max_occlusion,
                     "largest fraction of an object's cluster cut away");
      app.add_flag("--no-opencv", opt->no_opencv, "skip the OpenCV surface_matching baseline");
      app.add_flag("--no-pcl", opt->no_pcl, "skip the PCL PPFRegistration baseline");
      app.add_option("--open-set-scenes", opt->open_set_scenes,
                     "scenes per object, known and unknown variants, for the unknown-object rates "
                     "(0: none)")
          ->capture_default_str();
      app.add_flag("--quick", opt->quick,
                   "a small run (3 noise levels, 3 scenes, 1 baseline scene)");
      app.add_option("--seed", opt->seed, "seed of the scenes and the model sampling");
      app.add_option("--d-th", opt->d_th_rel,
                     "symmetric pruning: translation threshold d_th, x diameter (default 0.05)");
      app.add_option("--alpha-th", opt->alpha_th_deg,
                     "symmetric pruning: roll/pitch threshold alpha_th, degrees (default 12)");
      app.add_option("--sampling", opt->sampling_step_rel,
                     "model surflet spacing, x diameter, both modes (default 0.05)");
      app.add_option("--spread-margin", opt->spread_margin,
                     "bins: scene pairs this close to a bin edge also look up the neighbouring "
                     "key (0: off)")
          ->check(CLI::Range(0.0, 0.5));
      app.add_option("--scene-sampling", opt->scene_sampling_rel,
                     "scene voxel step of the perception path (symmetric_upright, open set), x "
                     "the smallest model diameter (0: only the |S| budget)")
          ->check(CLI::Range(0.0, 1.0));
      app.add_option("--min-points", opt->min_points,
                     "perception path: a finer scene step when the step leaves fewer surflets "
                     "(0: off)")
          ->capture_default_str()
          ->check(CLI::Range(0, 5000));
      app.add_option("--reference-fraction", opt->reference_fraction,
                     "|Rs| / |S|, every detector of ours")
          ->capture_default_str()
          ->check(CLI::Range(0.001, 1.0));
      app.add_option("--max-references", opt->max_references,
                     "at most this many reference points, every detector of ours (0: no cap)")
          ->capture_default_str()
          ->check(CLI::NonNegativeNumber);
      app.add_option("--spread-alpha", opt->spread_alpha,
                     "peaks on the accumulator smoothed over alpha (true/false)");
      return [opt] { return Run(*opt); };
    });

}  // namespace
}  // namespace kg::cli
