// kgrasp experiment --objects LIST --trials N --seed S --json FILE [--png FILE]
//   [--bundles DIR] [--push-fraction F] [--no-noise] [--reach cds|line]
//   [--faults all|KIND[:RATE],...] [--distractors N]
// Randomised simulated grasping episodes (object pose, camera noise, optional
// pushes mid-reach) and their statistics: success rate per object with 95%
// Wilson intervals, failure causes, detection accuracy, time per stage; with
// --faults, hardware faults injected in the simulation and each kind's
// recovery rate, and the safety invariants' violations. With --distractors N
// (the mixed-scene experiment) N unknown objects stand beside the target;
// --png then also draws <png>_distractors.png.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "bench/experiment/distractor_figure.h"
#include "bench/experiment/experiment.h"
#include "bench/experiment/experiment_figure.h"
#include "cli/command_registry.h"
#include "cli/command_table.h"
#include "cli/progress_line.h"
#include "runtime/arm/kuka_lwr4.h"
#include "runtime/common/atomic_file.h"
#include "runtime/common/error.h"
#include "runtime/pipeline/reach_generator.h"

namespace kg::cli {
namespace {

struct Options {
  std::vector<std::string> objects;
  int trials = 20;
  unsigned seed = 1;
  std::string json;
  std::string png;
  std::string bundles = "out/bundles";
  std::string reach = "cds";
  double push_fraction = 0.0;
  bool no_noise = false;
  std::string faults;
  int distractors = 0;
};

int Run(const Options& opt) {
  const ModelLibrary library = ModelLibrary::LoadFolder(opt.bundles);
  ExperimentOptions ex;
  ex.objects = opt.objects;
  ex.trials = opt.trials;
  ex.seed = opt.seed;
  ex.push_fraction = opt.push_fraction;
  ex.distractors = opt.distractors;
  ex.episode.camera.noise.enabled = !opt.no_noise;
  if (!opt.faults.empty()) ex.faults = ParseFaultRates(opt.faults);
  for (const std::string& name : ex.objects) {
    if (library.Find(name) < 0)
      throw InputError(opt.bundles + ": no bundle for object '" + name + "'");
  }
  GraspPipeline pipeline(library, KukaLwr4(ex.episode.world.gripper.X_GF().inverse()),
                         ex.scene.X_WB, ex.episode.world.gripper, MakeReachGenerator(opt.reach));
  ProgressLine progress;
  const ExperimentSummary s =
      RunExperiment(pipeline, ex, [&](int done, int total, const EpisodeRecord& r) {
        char line[96];
        std::snprintf(line, sizeof(line), "[%d/%d] %-12s %s", done, total, r.object.c_str(),
                      r.success ? "success" : ToString(r.cause));
        progress.Update(line);
      });
  progress.Finish();
  std::cout << "experiment: " << s.total.episodes << " episodes, seed " << opt.seed
            << ", camera noise " << (opt.no_noise ? "off" : "on") << ", push fraction "
            << opt.push_fraction << ", reach " << pipeline.reach().name()
            << (ex.faults.empty() ? "" : ", faults " + ex.faults.ToString()) << "\n"
            << s.Table();
  if (!opt.json.empty()) {
    WriteFileAtomically(opt.json, s.ToJson(ex));
    std::cout << "wrote " << opt.json << "\n";
  }
  if (!opt.png.empty()) {
    WriteExperimentFigure(s, opt.png);
    std::cout << "wrote " << opt.png << "\n";
    if (s.with_distractors.episodes > 0) {
      std::filesystem::path mixed(opt.png);
      mixed.replace_filename(mixed.stem().string() + "_distractors.png");
      WriteDistractorFigure(s, mixed);
      std::cout << "wrote " << mixed.string() << "\n";
    }
  }
  return 0;
}

const Registrar kReg("experiment", TopLevelDescription("experiment"), [](CLI::App& app) -> RunFn {
  auto opt = std::make_shared<Options>();
  app.add_option("--objects", opt->objects,
                 "objects, comma-separated; episode k grasps object k mod n")
      ->delimiter(',')
      ->required();
  app.add_option("--trials", opt->trials, "episodes")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--seed", opt->seed, "seed of the whole experiment")->capture_default_str();
  app.add_option("--json", opt->json, "write the summary and every episode as JSON");
  app.add_option("--png", opt->png,
                 "write a picture: success rates, failure causes, latency, stage times");
  app.add_option("--reach", opt->reach, "reach generator: cds (the paper's) or line (baseline)")
      ->capture_default_str()
      ->check(CLI::IsMember(ReachGeneratorNames()));
  app.add_option("--bundles", opt->bundles, "folder of model bundles (all are loaded)")
      ->capture_default_str();
  app.add_option("--push-fraction", opt->push_fraction,
                 "fraction of episodes with a push on the arm mid-reach")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  app.add_flag("--no-noise", opt->no_noise, "turn the camera's depth noise off");
  app.add_option("--faults", opt->faults,
                 "inject hardware faults: 'all' (one in every episode, kind drawn per episode) or "
                 "KIND[:RATE],... of dropped_frame, nan_frame, half_frame, object_pushed, "
                 "closed_on_nothing, lift_slip, command_refused (RATE in [0, 1], default 1)")
      ->check([](const std::string& text) {
        try {
          ParseFaultRates(text);
        } catch (const InputError& e) {
          return std::string(e.what());
        }
        return std::string();
      });
  app.add_option("--distractors", opt->distractors,
                 "unknown objects (kitchenware variants no bundle knows) beside the target in "
                 "every episode")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  return [opt] { return Run(*opt); };
});

}  // namespace
}  // namespace kg::cli
