// kgrasp run --scene FILE | --random [--seed S] [--objects mug,wine_glass]
//   [--bundles DIR] [--png DIR] [--html F] [--push] [--reach cds|line]
// One simulated grasping episode: every stage logged with its timing, the
// outcome checked against the simulation's ground truth, and optionally two
// pictures (bench/experiment/episode_figures.h): the camera view with the
// detection overlay, and the trajectory; and optionally a 3-D page of it
// (view/episode_view.h).

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <random>

#include "bench/experiment/episode_figures.h"
#include "bench/experiment/experiment.h"
#include "cli/command_registry.h"
#include "cli/command_table.h"
#include "runtime/arm/kuka_lwr4.h"
#include "runtime/common/atomic_file.h"
#include "runtime/common/error.h"
#include "runtime/pipeline/reach_generator.h"
#include "sim/scene/scene_geometry.h"
#include "sim/scene/scene_io.h"
#include "view/episode_view.h"

namespace kg::cli {
namespace {

struct Options {
  std::string scene;
  bool random = false;
  unsigned seed = 1;
  std::vector<std::string> objects{"mug"};
  std::string bundles = "out/bundles";
  std::string reach = "cds";
  std::string png;
  std::string html;
  bool push = false;
};

int Run(const Options& opt) {
  if (opt.scene.empty() == !opt.random)
    throw ArgumentError("give exactly one of --scene FILE and --random");
  const ModelLibrary library = ModelLibrary::LoadFolder(opt.bundles);
  ExperimentOptions ex;  // the experiment's table, arm base and episode settings
  Scene scene;
  auto make_pipeline = [&](const Pose& X_WB) {
    return std::make_unique<GraspPipeline>(
        library, KukaLwr4(ex.episode.world.gripper.X_GF().inverse()), X_WB,
        ex.episode.world.gripper, MakeReachGenerator(opt.reach));
  };
  if (!opt.html.empty()) CheckOutputFolder(opt.html);
  std::unique_ptr<GraspPipeline> pipeline = make_pipeline(ex.scene.X_WB);
  if (opt.random) {
    for (const std::string& name : opt.objects) {
      if (library.Find(name) < 0)
        throw InputError(opt.bundles + ": no bundle for object '" + name + "'");
    }
    scene = RandomReachableScene(*pipeline, opt.objects, ex, opt.seed);
  } else {
    scene = ReadSceneFile(opt.scene);
    LoadSceneGeometry(scene, opt.bundles);
    pipeline = make_pipeline(scene.X_WB);
  }
  SimEpisodeOptions eo = ex.episode;
  if (opt.push) eo.push = PushOptions{};
  std::cout << "scene: " << scene.objects.size() << " object(s)";
  for (const SceneObject& o : scene.objects) {
    std::printf(" %s at (%.3f, %.3f)", o.name.c_str(), o.X_WO.translation().x(),
                o.X_WO.translation().y());
  }
  std::cout << "; models: " << library.size() << "\n";
  std::mt19937 rng(opt.seed);
  const SimEpisodeResult r = RunSimEpisode(scene, *pipeline, eo, rng, [](const StageRecord& s) {
    std::printf("  %-9s %8.1f ms wall %6.2f s sim  %s%s\n", ToString(s.state), s.wall_ms, s.clock_s,
                s.failed ? "FAILED: " : "", s.detail.c_str());
    std::fflush(stdout);
  });
  std::printf(
      "perception-to-first-motion latency %.1f ms (segmentation %.1f, detection %.1f, selection "
      "%.1f)\n",
      r.pipeline.perception_ms, r.pipeline.perception.segmentation_ms,
      r.pipeline.perception.detection_ms,
      r.pipeline.perception_ms - r.pipeline.perception.segmentation_ms -
          r.pipeline.perception.detection_ms);
  if (r.true_object >= 0) {
    std::printf(
        "ground truth: target %s, detection %s (%.1f mm, %.2f deg), object rose %.3f m%s\n",
        r.true_name.c_str(), r.detection_correct ? "correct" : "WRONG",
        1000.0 * r.translation_error, r.axis_error * 180.0 / M_PI, r.object_rise,
        r.push_deflection > 0
            ? (", push deflected the tool " + std::to_string(r.push_deflection) + " m").c_str()
            : "");
  }
  std::cout << (r.success ? "SUCCESS" : "FAILURE") << ": "
            << (r.success ? r.detail : std::string(ToString(r.cause)) + " -- " + r.detail) << "\n";
  if (!opt.png.empty()) {
    std::filesystem::create_directories(opt.png);
    WriteFileAtomically(std::filesystem::path(opt.png) / "camera.png",
                        EpisodeCameraFigure(scene, eo, library, r).EncodePng());
    WriteFileAtomically(std::filesystem::path(opt.png) / "trajectory.png",
                        EpisodeTrajectoryFigure(r).EncodePng());
    std::cout << "wrote " << opt.png << "/camera.png and " << opt.png << "/trajectory.png\n";
  }
  if (!opt.html.empty()) {
    WriteFileAtomically(opt.html, view::ViewEpisode(scene, library, r,
                                                    "kgrasp run: seed " + std::to_string(opt.seed))
                                      .Html());
    std::cout << "wrote " << opt.html << "\n";
  }
  return r.success ? 0 : 4;
}

const Registrar kReg("run", TopLevelDescription("run"), [](CLI::App& app) -> RunFn {
  auto opt = std::make_shared<Options>();
  app.add_option("--scene", opt->scene, "scene file (JSON)");
  app.add_flag("--random", opt->random, "a random scene of --objects");
  app.add_option("--seed", opt->seed, "seed of the random scene and the episode")
      ->capture_default_str();
  app.add_option("--objects", opt->objects, "objects of the random scene, comma-separated")
      ->delimiter(',')
      ->capture_default_str();
  app.add_option("--reach", opt->reach, "reach generator: cds (the paper's) or line (baseline)")
      ->capture_default_str()
      ->check(CLI::IsMember(ReachGeneratorNames()));
  app.add_option("--bundles", opt->bundles, "folder of model bundles (all are loaded)")
      ->capture_default_str();
  app.add_option("--png", opt->png, "folder for camera.png and trajectory.png");
  app.add_option("--html", opt->html,
                 "3-D page of the episode (scene, tool path and reference, chosen grasp, stages)");
  app.add_flag("--push", opt->push, "push the arm mid-reach");
  return [opt] { return Run(*opt); };
});

}  // namespace
}  // namespace kg::cli
