#pragma once
// Writers for triangle meshes: Wavefront OBJ, PLY (ASCII or binary little
// endian) and binary STL. Files are written to "<path>.tmp.<pid>" and renamed
// into place, so a failure never leaves a partial file.

#include <filesystem>
#include <string>
#include <vector>

#include "runtime/geometry/triangle_mesh.h"

namespace kg {

enum class MeshFileFormat { kObj, kPlyAscii, kPlyBinary, kStl };

// The format for a path's extension (.obj, .ply -> binary PLY, .stl); throws
// kg::ArgumentError for any other extension.
MeshFileFormat MeshFileFormatFor(const std::filesystem::path& path);

// Writes `mesh` (metres) to `path`. OBJ and PLY keep shared vertices and
// full double precision (17 significant digits; binary PLY stores float64);
// STL stores float32 corners per face, as the format requires. Throws
// kg::InputError naming the file when it cannot be written.
void WriteMeshFile(const std::filesystem::path& path, const TriangleMesh& mesh,
                   MeshFileFormat format);

// Writes several meshes into one OBJ file, one object ("o <name>") each.
// `names` must have one entry per mesh.
void WriteObjGroups(const std::filesystem::path& path, const std::vector<TriangleMesh>& meshes,
                    const std::vector<std::string>& names);

}  // namespace kg
