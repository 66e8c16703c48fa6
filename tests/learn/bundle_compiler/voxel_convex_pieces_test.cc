#include "learn/bundle_compiler/voxel_convex_pieces.h"

#include <gtest/gtest.h>

#include "models/kitchenware.h"
#include "runtime/common/error.h"

namespace kg {
namespace {

bool InsideAnyPiece(const std::vector<TriangleMesh>& pieces, const Eigen::Vector3d& p) {
  for (const TriangleMesh& piece : pieces) {
    if (IsInside(piece, p)) return true;
  }
  return false;
}

TEST(VoxelConvexPiecesTest, PiecesAreClosedBoxesApproximatingTheSolid) {
  const KitchenObject can = MakeKitchenObject("soda_can");
  VoxelPiecesOptions opt;
  opt.cells_along_longest = 16;
  const VoxelPiecesResult r = VoxelConvexPieces(can.mesh, "soda_can", opt);
  ASSERT_FALSE(r.pieces.empty());
  double volume = 0.0;
  for (const TriangleMesh& piece : r.pieces) {
    EXPECT_TRUE(AnalyzeTopology(piece).watertight());
    EXPECT_GT(SignedVolume(piece), 0.0);
    volume += SignedVolume(piece);
  }
  EXPECT_NEAR(volume, r.solid_cells * std::pow(r.cell_size, 3), 1e-9);
  // A voxelised cylinder misses or adds about half a cell around its surface.
  EXPECT_NEAR(volume, SignedVolume(can.mesh), 0.15 * SignedVolume(can.mesh));
  // Greedy merging gives far fewer pieces than cells.
  EXPECT_LT(static_cast<int>(r.pieces.size()), r.solid_cells / 4);
}

TEST(VoxelConvexPiecesTest, TheMugsCavityStaysOpen) {
  const KitchenObject mug = MakeKitchenObject("mug");
  const VoxelPiecesResult r = VoxelConvexPieces(mug.mesh, "mug");
  ASSERT_FALSE(mug.cavity_probes.empty());
  for (const Eigen::Vector3d& probe : mug.cavity_probes)
    EXPECT_FALSE(InsideAnyPiece(r.pieces, probe));
  // The bottom below the cavity is solid.
  EXPECT_TRUE(InsideAnyPiece(r.pieces, Eigen::Vector3d(0.0, 0.0, 0.004)));
}

TEST(VoxelConvexPiecesTest, AnOpenSurfaceIsRejected) {
  TriangleMesh sheet;
  sheet.vertices.resize(3, 3);
  sheet.vertices << 0, 1, 0, 0, 0, 1, 0, 0, 0.5;
  sheet.faces.resize(3, 1);
  sheet.faces << 0, 1, 2;
  EXPECT_THROW(VoxelConvexPieces(sheet, "sheet"), InputError);
}

}  // namespace
}  // namespace kg
