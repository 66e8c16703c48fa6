#pragma once
// Import of users' mesh files (OBJ, PLY, STL) through assimp, with a report
// of what the file holds.
//
// Every triangle of every mesh in the file is kept, in the file's node
// transforms, converted to metres. Vertices at identical positions are merged
// (assimp's JoinIdenticalVertices after dropping normals and texture
// coordinates, then across the file's meshes), so STL files, which repeat
// every corner, come out connected. Nothing is repaired: holes, non-manifold
// edges and degenerate faces are counted, not fixed.

#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <vector>

#include "runtime/geometry/triangle_mesh.h"

namespace kg {

enum class MeshUnits { kMetres, kMillimetres, kCentimetres, kInches };

// "m", "mm", "cm" or "in"; throws kg::ArgumentError otherwise.
MeshUnits ParseMeshUnits(const std::string& text);
const char* ToString(MeshUnits units);
// Metres per file unit: 1, 0.001, 0.01, 0.0254.
double MetresPerUnit(MeshUnits units);

struct MeshImportOptions {
  MeshUnits units = MeshUnits::kMetres;  // unit of the file's coordinates
  double scale = 0.0;                    // metres per file unit when > 0 (overrides units)
  // Warn when the size looks like the wrong unit (callers that decide the
  // unit themselves, as PrepareMesh does, turn this off).
  bool check_size = true;
  // A bounding diagonal (after conversion to metres) outside
  // [min_plausible_size, max_plausible_size] gives a warning that the file
  // looks like it is in the other unit. Kitchenware is a few cm to ~0.5 m.
  double min_plausible_size = 0.01;  // metres; a 10 cm mug read as mm is 0.1 mm
  double max_plausible_size = 2.0;   // metres; a 10 cm mug read as m from mm is 100 m
  bool IsValid(std::string* error) const;
};

struct MeshImportReport {
  std::string file;
  std::string format;  // "obj", "ply" or "stl"
  MeshUnits units = MeshUnits::kMetres;
  double metres_per_unit = 1.0;         // the scale applied to the file's coordinates
  MeshTopology topology;                // after merging identical vertices
  std::int64_t source_meshes = 0;       // meshes in the file
  std::int64_t dropped_primitives = 0;  // points and lines (not triangles) skipped
  std::int64_t corners_read = 0;        // vertices as assimp read them, before merging
  Eigen::AlignedBox3d bounding_box;     // metres, file frame
  double bounding_diagonal = 0.0;       // metres
  double signed_volume = 0.0;           // cubic metres (meaningful when watertight)
  double surface_area = 0.0;            // square metres
  std::vector<std::string> warnings;    // e.g. the unit looks wrong; never printed by the library
};

struct ImportedMesh {
  TriangleMesh mesh;  // metres, the file's frame
  MeshImportReport report;
};

// Reads `path`. Throws kg::InputError naming the file for: a missing or
// unreadable file, an unsupported extension, an empty file, a file assimp
// cannot parse (with assimp's reason), a binary STL shorter than its header
// says, or a file without any triangle.
ImportedMesh ImportMesh(const std::filesystem::path& path, const MeshImportOptions& options = {});

}  // namespace kg
