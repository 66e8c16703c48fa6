// kgrasp bundle build --object NAME|--mesh FILE [--units m|mm|cm|in|auto] [--scale S]
//   [--up AXIS] [--symmetry z|none|auto] [--name NAME] [--demos DIR] [--seed S]
//   [--force] -o BUNDLE.h5
// Builds one object's model bundle (PPF model, grasps, reaching dynamics,
// collision pieces); skipped when the bundle is up to date with its sources.
// A mesh file is prepared as `mesh info` shows (unit, repair, object frame).
// kgrasp bundle build --cloud FILE.pcd|.ply --ppf-only [--units m|mm] -o B.h5
// builds a detection-only bundle (PPF model only) from a point cloud of one object.

#include <iostream>
#include <memory>

#include "cli/command_registry.h"
#include "cli/mesh_flags.h"
#include "cli/progress_line.h"
#include "learn/bundle_compiler/bundle_compiler.h"
#include "learn/bundle_compiler/cloud_bundle_compiler.h"
#include "runtime/common/error.h"

namespace kg::cli {
namespace {

struct Options {
  std::string object;
  std::string mesh;
  std::string cloud;
  bool ppf_only = false;
  MeshFlags mesh_flags;
  std::string name;
  std::string demos = "demos";
  std::string output;
  unsigned seed = 1;
  bool force = false;
};

int RunCloud(const Options& opt) {
  if (!opt.ppf_only) {
    throw ArgumentError(
        "--cloud builds a detection-only bundle: add --ppf-only (a point cloud gives no closed "
        "surface for grasps; build those from a mesh with --mesh)");
  }
  CloudBundleOptions options;
  options.name = opt.name;
  options.seed = opt.seed;
  if (opt.mesh_flags.units == "mm") {
    options.unit = LengthUnit::kMillimetres;
  } else if (opt.mesh_flags.units != "m" && opt.mesh_flags.units != "auto") {
    throw ArgumentError("--units: a cloud is in m or mm, got '" + opt.mesh_flags.units + "'");
  }
  const MeshFlags defaults;
  if (opt.mesh_flags.scale > 0 || opt.mesh_flags.up != defaults.up ||
      opt.mesh_flags.symmetry != defaults.symmetry || opt.mesh_flags.no_wrap) {
    throw ArgumentError("--scale, --up, --symmetry and --no-wrap apply to --mesh only");
  }
  const CloudBundleSummary s = CompileCloudBundle(opt.cloud, options, opt.output);
  std::cout << s.BriefReport() << "\nwrote " << opt.output << "\n";
  return 0;
}

int Run(const Options& opt) {
  if (!opt.object.empty() + !opt.mesh.empty() + !opt.cloud.empty() != 1)
    throw ArgumentError("give exactly one of --object, --mesh and --cloud");
  if (!opt.cloud.empty()) return RunCloud(opt);
  if (opt.ppf_only) throw ArgumentError("--ppf-only applies to --cloud only");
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
      app.add_option("--cloud", opt->cloud,
                     "a point cloud of one object (.pcd, .ply), with --ppf-only: a detection-only "
                     "bundle (normals estimated where the file has none)");
      app.add_flag("--ppf-only", opt->ppf_only, "with --cloud: build only the PPF model");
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
