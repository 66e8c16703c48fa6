// kgrasp mesh info FILE [--units m|mm] [--json]: import a user's mesh file
// (OBJ, PLY, STL) and print what it holds and what is wrong with it.

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/command_registry.h"
#include "models/mesh_import.h"

namespace kg::cli {
namespace {

struct Options {
  std::string file;
  std::string units = "m";
  bool json = false;
};

int Run(const Options& opt) {
  MeshImportOptions import_options;
  import_options.units = ParseMeshUnits(opt.units);
  const ImportedMesh imported = ImportMesh(opt.file, import_options);
  const MeshImportReport& r = imported.report;
  const MeshTopology& t = r.topology;
  const Eigen::Vector3d lo = r.bounding_box.min(), hi = r.bounding_box.max();
  if (opt.json) {
    nlohmann::json j;
    j["file"] = r.file;
    j["format"] = r.format;
    j["units"] = ToString(r.units);
    j["triangles"] = t.triangles;
    j["vertices"] = t.vertices;
    j["watertight"] = t.watertight();
    j["manifold"] = t.manifold();
    j["boundary_edges"] = t.boundary_edges;
    j["non_manifold_edges"] = t.non_manifold_edges;
    j["misoriented_edges"] = t.misoriented_edges;
    j["degenerate_faces"] = t.degenerate_faces;
    j["unused_vertices"] = t.unused_vertices;
    j["components"] = t.components;
    j["source_meshes"] = r.source_meshes;
    j["corners_read"] = r.corners_read;
    j["dropped_primitives"] = r.dropped_primitives;
    j["bounding_box_min_m"] = {lo.x(), lo.y(), lo.z()};
    j["bounding_box_max_m"] = {hi.x(), hi.y(), hi.z()};
    j["bounding_diagonal_m"] = r.bounding_diagonal;
    j["signed_volume_m3"] = r.signed_volume;
    j["surface_area_m2"] = r.surface_area;
    j["warnings"] = r.warnings;
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << r.file << " (" << r.format << ", read in " << ToString(r.units) << ")\n"
            << "  triangles          " << t.triangles << "\n"
            << "  vertices           " << t.vertices << " (merged from " << r.corners_read
            << " as read)\n"
            << "  watertight         " << (t.watertight() ? "yes" : "no") << "\n"
            << "  boundary edges     " << t.boundary_edges << "\n"
            << "  non-manifold edges " << t.non_manifold_edges << "\n"
            << "  misoriented edges  " << t.misoriented_edges << "\n"
            << "  degenerate faces   " << t.degenerate_faces << "\n"
            << "  components         " << t.components << "\n"
            << "  bounding box (m)   [" << lo.x() << ", " << lo.y() << ", " << lo.z() << "] .. ["
            << hi.x() << ", " << hi.y() << ", " << hi.z() << "]\n"
            << "  diagonal           " << r.bounding_diagonal << " m\n"
            << "  volume             " << r.signed_volume * 1e6 << " cm3"
            << (t.watertight() ? "" : " (not closed)") << "\n"
            << "  surface area       " << r.surface_area * 1e4 << " cm2\n";
  for (const std::string& w : r.warnings) std::cout << "  warning: " << w << "\n";
  return 0;
}

const Registrar kReg(
    "mesh info",
    "Import a mesh file (OBJ, PLY, STL) and report triangles, watertightness, non-manifold "
    "edges, degenerate faces and bounding box; exits non-zero on an unreadable file",
    [](CLI::App& app) -> RunFn {
      auto opt = std::make_shared<Options>();
      app.add_option("file", opt->file, "mesh file (.obj, .ply, .stl)")->required();
      app.add_option("--units", opt->units, "unit of the file's coordinates")
          ->check(CLI::IsMember({"m", "mm"}))
          ->capture_default_str();
      app.add_flag("--json", opt->json, "print JSON instead of text");
      return [opt] { return Run(*opt); };
    });

}  // namespace
}  // namespace kg::cli
