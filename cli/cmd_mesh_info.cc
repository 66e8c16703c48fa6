// kgrasp mesh info FILE [--units m|mm|cm|in|auto] [--scale S] [--up AXIS]
//   [--symmetry z|none|auto] [--json]: import a user's mesh file (OBJ, PLY,
// STL), print what it holds and what `bundle build --mesh` would do with it:
// the unit, the repair, the object frame (axis, symmetry, up, centring).

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/command_registry.h"
#include "cli/mesh_flags.h"
#include "models/mesh_preparation.h"

namespace kg::cli {
namespace {

struct Options {
  std::string file;
  MeshFlags mesh;
  bool json = false;
};

void PrintTopology(const char* title, const MeshTopology& t) {
  std::cout << "  " << title << ": " << t.triangles << " triangles, " << t.vertices << " vertices, "
            << t.components << " components; " << t.boundary_edges << " boundary, "
            << t.non_manifold_edges << " non-manifold, " << t.misoriented_edges
            << " misoriented edges, " << t.degenerate_faces << " degenerate faces -> "
            << (t.watertight() ? "closed" : "not closed") << "\n";
}

int Run(const Options& opt) {
  const PreparedMesh prepared = PrepareMesh(opt.file, opt.mesh.ToOptions());
  const MeshPreparationReport& r = prepared.report;
  const MeshImportReport& im = r.import;
  const Eigen::Vector3d lo = im.bounding_box.min(), hi = im.bounding_box.max();
  if (opt.json) {
    nlohmann::json j = nlohmann::json::parse(r.ToJson());
    j["format"] = im.format;
    j["corners_read"] = im.corners_read;
    j["source_meshes"] = im.source_meshes;
    j["dropped_primitives"] = im.dropped_primitives;
    j["bounding_box_min_m"] = {lo.x(), lo.y(), lo.z()};
    j["bounding_box_max_m"] = {hi.x(), hi.y(), hi.z()};
    j["bounding_diagonal_m"] = im.bounding_diagonal;
    j["surface_area_m2"] = im.surface_area;
    j["volume_m3"] = SignedVolume(prepared.mesh);
    j["warnings"] = im.warnings;
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << im.file << " (" << im.format << ", " << im.corners_read << " corners read)\n";
  PrintTopology("as read ", r.repair.before);
  std::cout << "  bounding box (m) [" << lo.x() << ", " << lo.y() << ", " << lo.z() << "] .. ["
            << hi.x() << ", " << hi.y() << ", " << hi.z() << "], file frame\n";
  std::cout << "  " << r.BriefReport() << "\n";
  PrintTopology("repaired", r.repair.after);
  std::cout << "  volume           " << SignedVolume(prepared.mesh) * 1e6 << " cm3, surface "
            << SurfaceArea(prepared.mesh) * 1e4 << " cm2\n"
            << "  total            " << r.seconds << " s\n";
  for (const std::string& w : im.warnings) std::cout << "  note: as read: " << w << "\n";
  return 0;
}

const Registrar kReg(
    "mesh info",
    "Import a mesh file (OBJ, PLY, STL) and show what a bundle build would do with it: unit, "
    "repair (weld, degenerate/duplicate faces, orientation, non-manifold edges, holes, wrap) and "
    "object frame (axis, symmetry, up, centring); exits non-zero on an unusable file",
    [](CLI::App& app) -> RunFn {
      auto opt = std::make_shared<Options>();
      app.add_option("file", opt->file, "mesh file (.obj, .ply, .stl)")->required();
      opt->mesh.Add(app);
      app.add_flag("--json", opt->json, "print JSON instead of text");
      return [opt] { return Run(*opt); };
    });

}  // namespace
}  // namespace kg::cli
