#pragma once
// The table as a triangle mesh, for the ray-cast camera.

#include "runtime/geometry/triangle_mesh.h"
#include "sim/scene/scene.h"

namespace kg {

// A closed box (8 vertices, 12 outward triangles), world frame, metres: top face at
// z = table.height, centred on table.centre, table.size along x and y,
// table.thickness deep. Throws kg::ArgumentError for a non-positive size or
// thickness.
TriangleMesh TableMesh(const Table& table);

}  // namespace kg
