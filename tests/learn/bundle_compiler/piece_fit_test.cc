#include "learn/bundle_compiler/piece_fit.h"

#include <gtest/gtest.h>

#include "models/convex_hull.h"
#include "models/kitchenware.h"
#include "runtime/common/error.h"

namespace kg {
namespace {

TEST(PieceFitTest, TheShippedMugPiecesFollowItsSurface) {
  const KitchenObject mug = MakeKitchenObject("mug");
  const PieceFit fit = MeasurePieceFit(mug.mesh, mug.convex_pieces);
  EXPECT_TRUE(fit.closed);
  EXPECT_EQ(fit.pieces, static_cast<int>(mug.convex_pieces.size()));
  EXPECT_LT(fit.coverage_max, 0.002);
  EXPECT_LT(fit.phantom_max, 0.002);
}

TEST(PieceFitTest, OneHullOfAMugIsPhantomMaterialInItsCavity) {
  const KitchenObject mug = MakeKitchenObject("mug");
  const PieceFit fit = MeasurePieceFit(mug.mesh, {ConvexHull(mug.mesh.vertices)});
  EXPECT_LT(fit.coverage_max, 1e-6);  // the hull holds the whole surface
  EXPECT_GT(fit.phantom_max, 0.02);   // ... and the cavity, centimetres from any wall
  EXPECT_EQ(fit.phantom_worst_piece, 0);
}

TEST(PieceFitTest, AMissingPartIsUncovered) {
  const KitchenObject mug = MakeKitchenObject("mug");
  std::vector<TriangleMesh> pieces = mug.convex_pieces;
  // Drop the pieces reaching highest: the rim is then bare.
  std::sort(pieces.begin(), pieces.end(), [](const TriangleMesh& a, const TriangleMesh& b) {
    return BoundingBox(a).max().z() < BoundingBox(b).max().z();
  });
  pieces.resize(pieces.size() / 2);
  const PieceFit fit = MeasurePieceFit(mug.mesh, pieces);
  EXPECT_GT(fit.coverage_max, 0.01);
  EXPECT_LT(fit.phantom_max, 0.002);
}

TEST(PieceFitTest, RejectsBadArguments) {
  const KitchenObject mug = MakeKitchenObject("mug");
  EXPECT_THROW(MeasurePieceFit(mug.mesh, {}), ArgumentError);
  PieceFitOptions bad;
  bad.surface_samples = 0;
  EXPECT_THROW(MeasurePieceFit(mug.mesh, mug.convex_pieces, bad), ArgumentError);
}

}  // namespace
}  // namespace kg
