#include "learn/bundle_compiler/shell_convex_pieces.h"

#include <gtest/gtest.h>

#include <cmath>

#include "learn/bundle_compiler/piece_fit.h"
#include "models/kitchenware.h"
#include "runtime/common/error.h"

namespace kg {
namespace {

constexpr double kTwoMillimetres = 0.002;

bool InAnyPiece(const std::vector<TriangleMesh>& pieces, const Eigen::Vector3d& p) {
  for (const TriangleMesh& piece : pieces) {
    if (IsInside(piece, p)) return true;
  }
  return false;
}

// The two-way property of the issue: every surface sample within 2 mm of a
// piece, every piece point inside the object or within 2 mm of its surface.
void ExpectTwoWayWithin2mm(const TriangleMesh& mesh, const ShellPiecesResult& r) {
  ASSERT_FALSE(r.pieces.empty());
  EXPECT_LE(r.pieces.size(), 128u);
  for (const TriangleMesh& piece : r.pieces) {
    EXPECT_TRUE(AnalyzeTopology(piece).watertight());
    EXPECT_GT(SignedVolume(piece), 0.0);
  }
  const PieceFit fit = MeasurePieceFit(mesh, r.pieces);
  EXPECT_LT(fit.coverage_max, kTwoMillimetres);
  EXPECT_LT(fit.phantom_max, kTwoMillimetres) << "worst piece " << fit.phantom_worst_piece;
}

class ThinWalledKitchenware : public ::testing::TestWithParam<const char*> {};

TEST_P(ThinWalledKitchenware, PiecesFollowTheWallsBothWays) {
  const KitchenObject obj = MakeKitchenObject(GetParam());
  const ShellPiecesResult r = ShellConvexPieces(obj.mesh, obj.name);
  EXPECT_TRUE(r.closed);
  ExpectTwoWayWithin2mm(obj.mesh, r);
  ASSERT_FALSE(obj.cavity_probes.empty());
  for (const Eigen::Vector3d& probe : obj.cavity_probes)
    EXPECT_FALSE(InAnyPiece(r.pieces, probe)) << probe.transpose();
}

INSTANTIATE_TEST_SUITE_P(Shell, ThinWalledKitchenware,
                         ::testing::Values("bowl", "mug", "wine_glass"));

// An open, single-sheet hemispherical shell (a scan of a bowl's inside):
// radius 6 cm, opening up.
TriangleMesh OpenHemisphere() {
  const int rings = 24, segments = 48;
  const double radius = 0.06;
  TriangleMesh m;
  m.vertices.resize(3, 1 + rings * segments);
  m.vertices.col(0) = Eigen::Vector3d(0, 0, 0);
  for (int i = 1; i <= rings; ++i) {
    const double polar = 0.5 * M_PI * i / rings;
    for (int j = 0; j < segments; ++j) {
      const double az = 2 * M_PI * j / segments;
      m.vertices.col(1 + (i - 1) * segments + j) =
          Eigen::Vector3d(radius * std::sin(polar) * std::cos(az),
                          radius * std::sin(polar) * std::sin(az), radius * (1 - std::cos(polar)));
    }
  }
  std::vector<Eigen::Vector3i> faces;
  auto at = [&](int i, int j) { return 1 + (i - 1) * segments + (j % segments); };
  for (int j = 0; j < segments; ++j) faces.emplace_back(0, at(1, j + 1), at(1, j));
  for (int i = 1; i < rings; ++i) {
    for (int j = 0; j < segments; ++j) {
      faces.emplace_back(at(i, j), at(i, j + 1), at(i + 1, j + 1));
      faces.emplace_back(at(i, j), at(i + 1, j + 1), at(i + 1, j));
    }
  }
  m.faces.resize(3, faces.size());
  for (size_t f = 0; f < faces.size(); ++f) m.faces.col(f) = faces[f];
  return m;
}

TEST(ShellConvexPiecesTest, AnOpenShellGetsThinSlabsAndKeepsItsCavity) {
  const TriangleMesh shell = OpenHemisphere();
  ASSERT_GT(AnalyzeTopology(shell).boundary_edges, 0);
  const ShellPiecesResult r = ShellConvexPieces(shell, "open shell");
  EXPECT_FALSE(r.closed);
  ExpectTwoWayWithin2mm(shell, r);
  for (double z : {0.01, 0.03, 0.05, 0.06})
    EXPECT_FALSE(InAnyPiece(r.pieces, Eigen::Vector3d(0, 0, z))) << z;
}

TEST(ShellConvexPiecesTest, TooFewPiecesIsALoudError) {
  const KitchenObject mug = MakeKitchenObject("mug");
  ShellPiecesOptions opt;
  opt.max_pieces = 8;
  try {
    ShellConvexPieces(mug.mesh, "mug", opt);
    FAIL() << "expected kg::InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mug: the collision decomposition needs more than 8"),
              std::string::npos)
        << e.what();
  }
}

// Asked to fit the budget, the same decomposition merges down to it and says
// that the pieces reach beyond the tolerance, by how much, and the measure
// agrees that they do.
TEST(ShellConvexPiecesTest, FittingTooFewPiecesMergesDownAndSaysSo) {
  const KitchenObject mug = MakeKitchenObject("mug");
  ShellPiecesOptions opt;
  opt.max_pieces = 8;
  opt.fit_to_max_pieces = true;
  const ShellPiecesResult r = ShellConvexPieces(mug.mesh, "mug", opt);
  EXPECT_LE(r.pieces.size(), 8u);
  EXPECT_FALSE(r.within_tolerance);
  EXPECT_GT(r.worst_reach, opt.split_tolerance);
  EXPECT_GT(MeasurePieceFit(mug.mesh, r.pieces).phantom_max, opt.split_tolerance);
}

TEST(ShellConvexPiecesTest, RejectsBadOptions) {
  const KitchenObject mug = MakeKitchenObject("mug");
  ShellPiecesOptions opt;
  opt.split_tolerance = 0;
  EXPECT_THROW(ShellConvexPieces(mug.mesh, "mug", opt), ArgumentError);
}

}  // namespace
}  // namespace kg
