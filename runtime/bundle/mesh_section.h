#pragma once
// Triangle meshes and collision geometry inside bundle sections.
//
// A mesh is two datasets: "<prefix>vertices" (V x 3 float64, metres) and
// "<prefix>faces" (F x 3 int32). The /collision section (kCollisionSection,
// bundle_sections.h) holds the object mesh, object frame, metres
// (mesh_vertices, mesh_faces) and its convex pieces concatenated
// (pieces_vertices, pieces_faces, with pieces_vertex_offsets and
// pieces_face_offsets of length P + 1; piece faces index the piece's own
// vertices).

#include <string>

#include "runtime/bundle/h5.h"
#include "runtime/geometry/collision_geometry.h"

namespace kg {

void WriteMesh(h5::Group& group, const std::string& prefix, const TriangleMesh& mesh);
// Validates shapes, finiteness and index ranges.
TriangleMesh ReadMesh(const h5::Group& group, const std::string& prefix);

// Writes `geometry` into `section`, the (empty) group from
// BundleWriter::CreateSection(kCollisionSection), in the layout above.
void WriteCollisionGeometry(h5::Group& section, const CollisionGeometry& geometry);
// Reads the layout above: the object mesh validated as ReadMesh does, the
// pieces' offsets and face indices checked. Throws kg::InputError naming the
// file and dataset.
CollisionGeometry ReadCollisionGeometry(const h5::Group& section);

}  // namespace kg
