#pragma once
// An object's geometry as simulation and collision checks need it.

#include <vector>

#include "runtime/geometry/triangle_mesh.h"

namespace kg {

struct CollisionGeometry {
  TriangleMesh mesh;                        // closed surface, object frame, metres
  std::vector<TriangleMesh> convex_pieces;  // convex solids whose union approximates the
                                            // object (cavities left open), object frame
};

}  // namespace kg
