#pragma once
// Convex pieces for physics (MuJoCo collides meshes by their convex hulls):
// pieces of a solid of revolution cut from convex cells of its profile, and
// pieces of a swept tube. Cavities stay open because no piece spans them.

#include <Eigen/Core>
#include <vector>

#include "runtime/geometry/triangle_mesh.h"

namespace kg {

// Pieces of the solid swept by the convex polygon `cell_rz` ((2 x n),
// metres, r >= 0, n >= 3) about the object z axis. A cell touching the axis
// (smallest r = 0) gives one piece: the hull of the cell turned to
// `num_wedges` angles (a convex solid of revolution approximated by a
// num_wedges-gon). Any other cell gives `num_wedges` annular wedges: piece j is
// the hull of the cell turned to 2 pi j / W and 2 pi (j + 1) / W. Pieces are
// closed outward meshes, object frame. Throws kg::ArgumentError on a bad cell
// or num_wedges < 3.
std::vector<TriangleMesh> RevolvedCellPieces(const Eigen::Matrix2Xd& cell_rz, int num_wedges);

// Pieces along a tube: piece k is the hull of the vertices of rings
// k g .. (k + 1) g (g = `rings_per_piece` segments; the last piece may be
// shorter). `rings` index `mesh.vertices`. Throws kg::ArgumentError on bad
// indices, fewer than 2 rings or rings_per_piece < 1.
std::vector<TriangleMesh> TubePieces(const TriangleMesh& mesh,
                                     const std::vector<std::vector<int>>& rings,
                                     int rings_per_piece);

}  // namespace kg
