// kgrasp bundle build --object NAME|--mesh FILE [--units m|mm|cm|in|auto] [--scale S]
//   [--up AXIS] [--symmetry z|none|auto] [--name NAME] [--demos DIR] [--seed S]
//   [--force] -o BUNDLE.h5
// Builds one object's model bundle (PPF model, grasps, reaching dynamics,
// collision pieces); skipped when the bundle is up to date with its sources.
// A mesh file is prepared as `mesh info` shows (unit, repair, object frame).

#include <iostream>
#include <memory>

#include "cli/command_registry.h"
#include "cli/mesh_flags.h"
#include "cli/progress_line.h"
#include "learn/bundle_compiler/bundle_compiler.h"
#include "runtime/common/error.h"

namespace kg::cli {
namespace {

struct Options {
  std::string object;
  std::string mesh;
  MeshFlags mesh_flags;
  std::string name;
  std::string demos = "demos";
  std::string output;
  unsigned seed = 1;
  bool force = false;
};

int Run(const Options& opt) {
  if (opt.object.empty() == opt.mesh.empty())
    throw ArgumentError("give exactly one of --object and --mesh");
  const MeshFlags defaults;
  if (!opt.object.empty() && (opt.mesh_flags.units != defaults.units || opt.mesh_flags.scale > 0 ||
                              opt.mesh_flags.up != defaults.up || opt.mesh_flags.no_wrap)) {
    throw ArgumentError("--units, --scale, --up and --no-wrap apply to --mesh only");
  }
  BundleSource src = opt.object.empty()
                         ? BundleSource::MeshFile(opt.mesh, opt.mesh_flags.ToOptions(), opt.demos)
                         : BundleSource::Kitchenware(opt.object, opt.demos);
  src.name = opt.name;
  if (opt.mesh_flags.symmetry != "auto") src.symmetry = ParseSymmetry(opt.mesh_flags.symmetry);
  BundleCompilerOptions options;
  options.seed = opt.seed;
  options.force = opt.force;
  ProgressLine progress;
  const BundleBuildSummary s =
      CompileBundle(src, options, opt.output, [&](const std::string& stage, double f) {
        // A stage reports 0 as it starts; the percentage shows only within it.
        const std::string percent =
            f > 0.0 ? " " + std::to_string(static_cast<int>(100.0 * f)) + "%" : "";
        progress.Update("  building: " + stage + percent);
      });
  progress.Finish();
  std::cout << s.BriefReport() << "\n" << (s.cached ? "kept " : "wrote ") << opt.output << "\n";
  return 0;
}

const Registrar kReg(
    "bundle build",
    "Build one object's model bundle: PPF model, grasp database, reaching dynamics and collision "
    "pieces "
    "(skipped when the bundle is up to date with its sources)",
    [](CLI::App& app) -> RunFn {
      auto opt = std::make_shared<Options>();
      app.add_option("--object", opt->object,
                     "a shipped object (mug, wine_glass, soda_can, tapered_cup, bowl, plate)");
      app.add_option("--mesh", opt->mesh,
                     "a mesh file (.obj, .ply, .stl): repaired and put in its object frame");
      opt->mesh_flags.Add(app);
      app.add_option("--name", opt->name,
                     "object name in the bundle (default: the object, or the mesh file's stem)");
      app.add_option("--demos", opt->demos, "folder of reach demonstration CSVs")
          ->capture_default_str();
      app.add_option("--seed", opt->seed, "seed of every random choice")->capture_default_str();
      app.add_flag("--force", opt->force, "rebuild even when the bundle is up to date");
      app.add_option("-o,--output", opt->output, "bundle file to write (.h5)")->required();
      return [opt] { return Run(*opt); };
    });

}  // namespace
}  // namespace kg::cli
