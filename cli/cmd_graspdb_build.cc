// kgrasp graspdb build --mesh FILE|--object NAME [--units ...] [--up ...] -o BUNDLE.h5:
// the grasp database of one object (BADGr boxes, WSG 50 hypotheses, FCL
// checks, quality) written as the /grasps section of a bundle, plus a PNG. A
// mesh file is prepared as by `bundle build --mesh` (cli/mesh_flags.h).

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/command_registry.h"
#include "cli/mesh_flags.h"
#include "cli/progress_line.h"
#include "grasp_db/database/grasp_database.h"
#include "grasp_db/database/grasp_figure.h"
#include "models/kitchenware.h"
#include "models/mesh_preparation.h"
#include "runtime/bundle/bundle_sections.h"
#include "runtime/bundle/bundle_writer.h"
#include "runtime/common/error.h"
#include "runtime/common/hash.h"
#include "runtime/grasp/grasp_set_io.h"

namespace kg::cli {
namespace {

struct Options {
  std::string mesh;
  std::string object;
  MeshFlags mesh_flags;
  std::string name;
  std::string output;
  std::string png;
  unsigned seed = 1;
  double friction = 0.5;
  bool no_shift_rule = false;
  int top = 5;
};

struct Source {
  TriangleMesh mesh;
  BundleMeta meta;
  std::string label;             // for messages: the file or "object <name>"
  std::string preparation_json;  // a mesh file's MeshPreparationReport, or empty
};

Source LoadSource(const Options& opt) {
  Source s;
  if (!opt.object.empty()) {
    const KitchenObject obj = MakeKitchenObject(opt.object);
    s.mesh = obj.mesh;
    s.meta.name = obj.name;
    s.meta.symmetry = obj.symmetry;
    s.meta.source_hash = obj.spec_hash;
    s.label = "object " + obj.name;
    return s;
  }
  PreparedMesh prepared = PrepareMesh(opt.mesh, opt.mesh_flags.ToOptions());
  std::cout << opt.mesh << "\n  " << prepared.report.BriefReport() << "\n";
  s.mesh = std::move(prepared.mesh);
  s.meta.name = opt.name.empty() ? std::filesystem::path(opt.mesh).stem().string() : opt.name;
  s.meta.symmetry = prepared.symmetry;
  s.meta.source_hash = HashFile(opt.mesh);
  s.preparation_json = prepared.report.ToJson();
  s.label = opt.mesh;
  return s;
}

int Run(const Options& opt) {
  if (opt.mesh.empty() == opt.object.empty())
    throw ArgumentError("give exactly one of --mesh FILE or --object NAME");
  if (opt.top < 0) throw ArgumentError("--top must be >= 0");
  const std::filesystem::path out_dir = std::filesystem::path(opt.output).parent_path();
  if (!out_dir.empty() && !std::filesystem::is_directory(out_dir)) {
    throw InputError(opt.output + ": output folder '" + out_dir.string() + "' does not exist");
  }
  Source src = LoadSource(opt);

  GraspDatabaseOptions options;
  options.seed = opt.seed;
  options.quality.friction = opt.friction;
  options.check.shift_rule = !opt.no_shift_rule;
  ProgressLine progress;
  const GraspDatabase db =
      BuildGraspDatabase(src.mesh, src.label, options, [&](const std::string& stage, double f) {
        progress.Update("[graspdb] " + stage + " " + std::to_string(static_cast<int>(100 * f)) +
                        "%");
      });
  progress.Update("[graspdb] done");
  progress.Finish();

  src.meta.seed = opt.seed;
  nlohmann::json params = nlohmann::json::parse(options.ToJson());
  if (!src.preparation_json.empty())
    params["preparation"] = nlohmann::json::parse(src.preparation_json);
  src.meta.build_params = params.dump();
  {
    BundleWriter writer(opt.output, src.meta);
    {
      h5::Group section = writer.CreateSection(kGraspSection);
      WriteGraspSet(section, db.grasps);
    }
    writer.Commit();
  }
  const std::string png =
      opt.png.empty()
          ? std::filesystem::path(opt.output).replace_extension("").string() + "_grasps.png"
          : opt.png;
  DrawGraspFigure(db.decomposition, db.grasps, options.gripper, opt.top,
                  src.meta.name + ": " + std::to_string(db.summary.boxes) + " boxes, " +
                      std::to_string(db.summary.kept) + " grasps (best " + std::to_string(opt.top) +
                      " drawn)",
                  png);

  const GraspDatabaseSummary& s = db.summary;
  std::printf("%s: %d triangles\n%s\n", src.meta.name.c_str(), s.triangles,
              s.BriefReport().c_str());
  if (!db.grasps.empty()) {
    const Grasp& g = db.grasps[0];
    std::printf(
        "best grasp: score %.3f, approach (%.2f %.2f %.2f), opening %.1f mm, width %.1f mm, %s\n",
        g.score, g.approach_O().x(), g.approach_O().y(), g.approach_O().z(), 1e3 * g.opening,
        1e3 * g.width, g.force_closure ? "force closure" : "not force closure");
  }
  std::printf("wrote %s (/grasps) and %s\n", opt.output.c_str(), png.c_str());
  return 0;
}

const Registrar kReg(
    "graspdb build",
    "Build an object's grasp database (BADGr boxes, WSG 50, FCL) into a bundle's /grasps section",
    [](CLI::App& app) -> RunFn {
      auto opt = std::make_shared<Options>();
      app.add_option("--mesh", opt->mesh,
                     "mesh file (.obj, .ply, .stl): repaired and put in its object frame");
      app.add_option("--object", opt->object,
                     "shipped kitchenware name (mug, wine_glass, soda_can, ...)");
      opt->mesh_flags.Add(app);
      app.add_option("--name", opt->name, "object name for --mesh (default: the file's stem)");
      app.add_option("-o,--output", opt->output, "bundle to write (.h5)")->required();
      app.add_option("--png", opt->png, "figure to write (default: <output>_grasps.png)");
      app.add_option("--seed", opt->seed, "seed of the surface sampling and pose noise")
          ->capture_default_str();
      app.add_option("--friction", opt->friction, "Coulomb friction of the antipodal test")
          ->capture_default_str();
      app.add_flag("--no-shift-rule", opt->no_shift_rule,
                   "drop one-sided collisions instead of shifting");
      app.add_option("--top", opt->top, "best grasps drawn in the figure")->capture_default_str();
      return [opt] { return Run(*opt); };
    });

}  // namespace
}  // namespace kg::cli
