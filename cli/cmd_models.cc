// kgrasp models -o DIR [--objects a,b] [--bundles DIR]: generate the shipped
// kitchenware, write each mesh and its convex pieces (OBJ), and optionally one
// model bundle per object with its /collision section.

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli/command_registry.h"
#include "cli/command_table.h"
#include "cli/progress_line.h"
#include "models/kitchenware.h"
#include "models/mesh_export.h"
#include "models/piece_coverage.h"
#include "runtime/bundle/bundle_sections.h"
#include "runtime/bundle/bundle_writer.h"
#include "runtime/bundle/mesh_section.h"
#include "runtime/common/error.h"

namespace kg::cli {
namespace {

struct Options {
  std::string output;
  std::vector<std::string> objects;
  std::string bundles;
  int check_pieces = 0;  // Monte Carlo samples for the piece coverage table (0: skip)
};

void MakeFolder(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) {
    throw InputError(dir + ": cannot create the output folder" + (ec ? ": " + ec.message() : ""));
  }
}

void WriteBundle(const KitchenObject& obj, const std::filesystem::path& path) {
  BundleMeta meta;
  meta.name = obj.name;
  meta.symmetry = obj.symmetry;
  meta.seed = 0;  // the generator draws no random numbers
  meta.source_hash = obj.spec_hash;
  meta.build_params = obj.spec_json;
  BundleWriter writer(path, meta);
  h5::Group collision = writer.CreateSection(kCollisionSection);
  WriteCollisionGeometry(collision, obj.collision());
  writer.Commit();
}

// Monte Carlo coverage of each solid by its convex pieces (seed 1).
void PrintPieceCoverage(const std::vector<KitchenObject>& objects, int samples) {
  std::cout << "\nconvex pieces vs solid (" << samples << " Monte Carlo samples, seed 1)\n"
            << std::left << std::setw(12) << "object" << std::right << std::setw(13)
            << "union/solid" << std::setw(10) << "+/- 1sd" << std::setw(16) << "union outside %"
            << std::setw(13) << "uncovered %" << std::setw(15) << "cavities open"
            << "\n";
  ProgressLine progress;
  for (const KitchenObject& obj : objects) {
    progress.Update("checking " + obj.name);
    PieceCoverageOptions options;
    options.samples = samples;
    const PieceCoverage c = EstimatePieceCoverage(obj.mesh, obj.convex_pieces, options);
    const bool open = CavitiesOpen(obj.mesh, obj.convex_pieces, obj.cavity_probes);
    const double v = obj.analytic_volume;
    std::cout << std::left << std::setw(12) << obj.name << std::right << std::fixed
              << std::setprecision(3) << std::setw(13) << c.union_volume / v << std::setw(10)
              << c.union_standard_error / v << std::setprecision(1) << std::setw(16)
              << 100.0 * c.union_outside_solid / v << std::setw(13) << 100.0 * c.solid_uncovered / v
              << std::setw(15)
              << (obj.cavity_probes.empty() ? "(solid)"
                  : open                    ? "yes"
                                            : "NO")
              << "\n";
    std::cout.unsetf(std::ios::fixed);
  }
  progress.Finish();
}

int Run(const Options& opt) {
  const std::vector<std::string> known = KitchenwareNames();
  const std::vector<std::string> names = opt.objects.empty() ? known : opt.objects;
  for (const std::string& n : names) {
    if (std::find(known.begin(), known.end(), n) == known.end())
      MakeKitchenObject(n);  // throws, listing the names
  }
  // Build every object before writing, so a failure leaves no partial output.
  std::vector<KitchenObject> objects;
  ProgressLine progress;
  for (size_t k = 0; k < names.size(); ++k) {
    progress.Update("[" + std::to_string(k + 1) + "/" + std::to_string(names.size()) +
                    "] building " + names[k]);
    objects.push_back(MakeKitchenObject(names[k]));
  }
  progress.Finish();
  MakeFolder(opt.output);
  if (!opt.bundles.empty()) MakeFolder(opt.bundles);

  std::cout << std::left << std::setw(12) << "object" << std::right << std::setw(10) << "triangles"
            << std::setw(11) << "watertight" << std::setw(12) << "volume cm3" << std::setw(13)
            << "analytic cm3" << std::setw(9) << "error %" << std::setw(8) << "pieces"
            << std::setw(10) << "symmetry"
            << "\n";
  for (const KitchenObject& obj : objects) {
    const std::filesystem::path dir(opt.output);
    WriteMeshFile(dir / (obj.name + ".obj"), obj.mesh, MeshFileFormat::kObj);
    std::vector<std::string> piece_names;
    for (size_t p = 0; p < obj.convex_pieces.size(); ++p) {
      std::ostringstream n;
      n << obj.name << "_piece_" << std::setw(2) << std::setfill('0') << p;
      piece_names.push_back(n.str());
    }
    WriteObjGroups(dir / (obj.name + "_pieces.obj"), obj.convex_pieces, piece_names);
    if (!opt.bundles.empty())
      WriteBundle(obj, std::filesystem::path(opt.bundles) / (obj.name + ".h5"));

    const MeshTopology t = AnalyzeTopology(obj.mesh);
    const double volume = SignedVolume(obj.mesh);
    std::cout << std::left << std::setw(12) << obj.name << std::right << std::setw(10)
              << t.triangles << std::setw(11) << (t.watertight() ? "yes" : "NO") << std::fixed
              << std::setprecision(2) << std::setw(12) << volume * 1e6 << std::setw(13)
              << obj.analytic_volume * 1e6 << std::setw(9)
              << 100.0 * (volume - obj.analytic_volume) / obj.analytic_volume << std::setw(8)
              << obj.convex_pieces.size() << std::setw(10) << ToString(obj.symmetry) << "\n";
    std::cout.unsetf(std::ios::fixed);
  }
  if (opt.check_pieces > 0) PrintPieceCoverage(objects, opt.check_pieces);
  std::cout << "meshes and convex pieces (OBJ, metres) in " << opt.output << "\n";
  if (!opt.bundles.empty())
    std::cout << "bundles (.h5, /meta and /collision) in " << opt.bundles << "\n";
  return 0;
}

const Registrar kReg("models", TopLevelDescription("models"), [](CLI::App& app) -> RunFn {
  auto opt = std::make_shared<Options>();
  app.add_option("-o,--output", opt->output, "folder for <name>.obj and <name>_pieces.obj")
      ->required();
  app.add_option("--objects", opt->objects, "comma-separated subset (default: all)")
      ->delimiter(',');
  app.add_option("--bundles", opt->bundles,
                 "also write <name>.h5 model bundles (meta + collision) here");
  app.add_option("--check-pieces", opt->check_pieces,
                 "also estimate how well the convex pieces cover each solid, with this many "
                 "Monte Carlo samples (slow: samples x triangles)")
      ->check(CLI::NonNegativeNumber);
  return [opt] { return Run(*opt); };
});

}  // namespace
}  // namespace kg::cli
