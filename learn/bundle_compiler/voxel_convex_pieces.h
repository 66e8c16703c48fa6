#pragma once
// Convex pieces for an imported mesh (MuJoCo collides meshes by their convex
// hulls, so a hollow object needs a decomposition to keep its cavity). The
// solid is voxelised on a regular grid (a cell is solid when its centre is
// inside the mesh, by signed ray crossings along z), solid cells are merged
// greedily into axis-aligned boxes (grow along x, then y, then z), and every
// box becomes one closed convex piece. The union matches the solid to about
// half a cell; cavities wider than about one cell stay open. The shipped
// kitchenware brings exact pieces of its own and does not use this.

#include <string>
#include <vector>

#include "runtime/geometry/triangle_mesh.h"

namespace kg {

struct VoxelPiecesOptions {
  int cells_along_longest = 40;  // grid cells along the bounding box's longest side (>= 2)
  int max_pieces = 200;          // more boxes than this: kg::InputError (the mesh is too intricate)

  bool IsValid(std::string* error) const;
};

struct VoxelPiecesResult {
  std::vector<TriangleMesh> pieces;  // closed outward boxes, the mesh's frame, metres
  double cell_size = 0;              // metres
  int solid_cells = 0;               // cells whose centre is inside the mesh
};

// Throws kg::ArgumentError for invalid options or an empty mesh, and
// kg::InputError naming `name` when no cell centre lies inside the mesh (an
// open or inverted surface) or the pieces exceed max_pieces.
VoxelPiecesResult VoxelConvexPieces(const TriangleMesh& mesh, const std::string& name,
                                    const VoxelPiecesOptions& options = {});

}  // namespace kg
