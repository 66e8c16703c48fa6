#pragma once
// What the grasp database needs of an object mesh, checked up front so a
// corrupt mesh gives a clear error instead of a wrong grasp set.

#include <string>

#include "runtime/geometry/triangle_mesh.h"

namespace kg {

// Throws kg::InputError("<name>: ...") when `mesh_O` has no triangles, a
// non-finite vertex, a face index out of range, zero surface area, holes
// (boundary edges) or inconsistently oriented faces (the inside test needs a
// closed, consistently oriented surface), or negative volume (faces pointing
// inwards). Non-manifold edges (closed parts touching) are accepted.
void CheckGraspMesh(const TriangleMesh& mesh_O, const std::string& name);

}  // namespace kg
