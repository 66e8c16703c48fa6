// Convex pieces for physics: each piece is convex and closed, their union
// approximates the solid, and the cavities stay open.

#include "models/convex_pieces.h"

#include <gtest/gtest.h>

#include <random>

#include "models/convex_hull.h"
#include "models/kitchenware.h"
#include "models/piece_coverage.h"
#include "runtime/common/error.h"

namespace kg {
namespace {

struct Halfspaces {
  Eigen::Matrix3Xd normals;  // (3 x F) unit outward
  Eigen::VectorXd offsets;   // (F)
  Eigen::AlignedBox3d box;
};

Halfspaces PlanesOf(const TriangleMesh& piece) {
  Halfspaces h;
  h.normals.resize(3, piece.num_faces());
  h.offsets.resize(piece.num_faces());
  for (Eigen::Index f = 0; f < piece.num_faces(); ++f) {
    h.normals.col(f) = piece.face_cross(f).normalized();
    h.offsets(f) = h.normals.col(f).dot(piece.corner(f, 0));
  }
  h.box = BoundingBox(piece);
  return h;
}

bool InsideConvex(const Halfspaces& h, const Eigen::Vector3d& p) {
  if (!h.box.contains(p)) return false;
  for (Eigen::Index f = 0; f < h.offsets.size(); ++f) {
    if (h.normals.col(f).dot(p) > h.offsets(f)) return false;
  }
  return true;
}

// Largest distance of any vertex in front of any face plane (<= 0 for a convex piece).
double ConvexityViolation(const TriangleMesh& piece) {
  const Halfspaces h = PlanesOf(piece);
  double worst = -1.0;
  for (Eigen::Index f = 0; f < piece.num_faces(); ++f) {
    for (Eigen::Index i = 0; i < piece.num_vertices(); ++i) {
      worst = std::max(worst, h.normals.col(f).dot(piece.vertices.col(i)) - h.offsets(f));
    }
  }
  return worst;
}

class EveryObject : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryObject, PiecesAreClosedAndConvex) {
  const KitchenObject obj = MakeKitchenObject(GetParam());
  ASSERT_GE(obj.convex_pieces.size(), 1u);
  EXPECT_LE(obj.convex_pieces.size(), 80u);  // keeps physics fast
  for (size_t k = 0; k < obj.convex_pieces.size(); ++k) {
    const TriangleMesh& piece = obj.convex_pieces[k];
    const MeshTopology t = AnalyzeTopology(piece);
    EXPECT_TRUE(t.watertight()) << "piece " << k;
    EXPECT_EQ(t.components, 1) << "piece " << k;
    EXPECT_GT(SignedVolume(piece), 0.0) << "piece " << k;
    EXPECT_LE(ConvexityViolation(piece), 1e-10) << "piece " << k;
  }
}

TEST_P(EveryObject, UnionApproximatesTheSolidAndCavitiesStayOpen) {
  const KitchenObject obj = MakeKitchenObject(GetParam());
  std::vector<Halfspaces> pieces;
  Eigen::AlignedBox3d box = BoundingBox(obj.mesh);
  for (const TriangleMesh& p : obj.convex_pieces) {
    pieces.push_back(PlanesOf(p));
    box.extend(pieces.back().box);
  }
  const auto in_union = [&](const Eigen::Vector3d& p) {
    for (const Halfspaces& h : pieces) {
      if (InsideConvex(h, p)) return true;
    }
    return false;
  };
  for (const Eigen::Vector3d& probe : obj.cavity_probes)
    EXPECT_FALSE(in_union(probe)) << probe.transpose();

  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> ux(box.min().x(), box.max().x()),
      uy(box.min().y(), box.max().y()), uz(box.min().z(), box.max().z());
  const int n = 200000;
  int hits = 0;
  for (int i = 0; i < n; ++i) hits += in_union(Eigen::Vector3d(ux(rng), uy(rng), uz(rng)));
  const double union_volume = box.volume() * hits / n;
  EXPECT_NEAR(union_volume / obj.analytic_volume, 1.0, 0.05)
      << "union " << union_volume << " m3, solid " << obj.analytic_volume << " m3";
}

INSTANTIATE_TEST_SUITE_P(Kitchenware, EveryObject, ::testing::ValuesIn(KitchenwareNames()),
                         [](const auto& info) { return info.param; });

TEST(ConvexPieces, CavityCentresOfMugAndGlassAreOutsideEveryPiece) {
  const KitchenObject mug = MakeKitchenObject("mug");
  const KitchenObject glass = MakeKitchenObject("wine_glass");
  const Eigen::Vector3d mug_centre(0.0, 0.0, 0.051), glass_centre(0.0, 0.0, 0.12);
  for (const TriangleMesh& p : mug.convex_pieces)
    EXPECT_FALSE(InsideConvex(PlanesOf(p), mug_centre));
  for (const TriangleMesh& p : glass.convex_pieces)
    EXPECT_FALSE(InsideConvex(PlanesOf(p), glass_centre));
}

TEST(ConvexPieces, WedgesOfAnAnnulusTileIt) {
  // A ring r in [1, 2], z in [0, 1]: 24 wedges, inner and outer chords.
  const Eigen::Matrix2Xd cell = (Eigen::Matrix2Xd(2, 4) << 1, 2, 2, 1, 0, 0, 1, 1).finished();
  const auto wedges = RevolvedCellPieces(cell, 24);
  ASSERT_EQ(wedges.size(), 24u);
  double v = 0.0;
  for (const auto& w : wedges) v += SignedVolume(w);
  // Each wedge is a prism over the trapezoid between the two chords.
  EXPECT_NEAR(v, 24 * 0.5 * std::sin(2 * M_PI / 24) * (4.0 - 1.0), 1e-12);
  const auto disk =
      RevolvedCellPieces((Eigen::Matrix2Xd(2, 4) << 0, 1, 1, 0, 0, 0, 1, 1).finished(), 24);
  ASSERT_EQ(disk.size(), 1u);
  EXPECT_NEAR(SignedVolume(disk[0]), 12 * std::sin(2 * M_PI / 24), 1e-12);
  EXPECT_THROW(RevolvedCellPieces(cell, 2), ArgumentError);
}

TEST(PieceCoverage, MeasuresOverlapAndGaps) {
  // Solid: the unit cube. Pieces: its lower half, and a box from z = 0.75 to 1.25.
  const auto box = [](double z0, double z1) {
    Eigen::Matrix3Xd pts(3, 8);
    for (int k = 0; k < 8; ++k) pts.col(k) << (k & 1), (k >> 1) & 1, (k >> 2) & 1 ? z1 : z0;
    return ConvexHull(pts);
  };
  const TriangleMesh cube = box(0.0, 1.0);
  PieceCoverageOptions options;
  options.samples = 40000;
  const PieceCoverage c = EstimatePieceCoverage(cube, {box(0.0, 0.5), box(0.75, 1.25)}, options);
  EXPECT_NEAR(c.box_volume, 1.25, 1e-12);
  EXPECT_NEAR(c.solid_volume, 1.0, 0.02);
  EXPECT_NEAR(c.union_volume, 1.0, 0.02);
  EXPECT_NEAR(c.union_outside_solid, 0.25, 0.02);
  EXPECT_NEAR(c.solid_uncovered, 0.25, 0.02);
  EXPECT_GT(c.union_standard_error, 0.0);
  EXPECT_LT(c.union_standard_error, 0.01);
  EXPECT_TRUE(InsideAnyConvexPiece({box(0.0, 0.5)}, Eigen::Vector3d(0.5, 0.5, 0.25)));
  EXPECT_FALSE(InsideAnyConvexPiece({box(0.0, 0.5)}, Eigen::Vector3d(0.5, 0.5, 0.6)));
  options.samples = 0;
  EXPECT_THROW(EstimatePieceCoverage(cube, {}, options), ArgumentError);
}

TEST(PieceCoverage, CavitiesAreOpenWhenEveryProbeIsOutsideSolidAndPieces) {
  // Solid: the unit cube; one piece: a box above it, from z = 1.5 to 2.
  Eigen::Matrix3Xd pts(3, 8);
  for (int k = 0; k < 8; ++k) pts.col(k) << (k & 1), (k >> 1) & 1, (k >> 2) & 1;
  const TriangleMesh cube = ConvexHull(pts);
  pts.row(2) = pts.row(2) * 0.5 + Eigen::RowVectorXd::Constant(8, 1.5);
  const std::vector<TriangleMesh> pieces = {ConvexHull(pts)};
  const Eigen::Vector3d outside(0.5, 0.5, 1.25), in_solid(0.5, 0.5, 0.5), in_piece(0.5, 0.5, 1.75);
  EXPECT_TRUE(CavitiesOpen(cube, pieces, {outside}));
  EXPECT_TRUE(CavitiesOpen(cube, pieces, {}));
  EXPECT_FALSE(CavitiesOpen(cube, pieces, {outside, in_solid}));
  EXPECT_FALSE(CavitiesOpen(cube, pieces, {in_piece, outside}));
  const KitchenObject mug = MakeKitchenObject("mug");
  EXPECT_TRUE(CavitiesOpen(mug.mesh, mug.convex_pieces, mug.cavity_probes));
}

TEST(ConvexHull, CubeWithInteriorPoints) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.1, 0.9);
  Eigen::Matrix3Xd pts(3, 8 + 50);
  for (int k = 0; k < 8; ++k) pts.col(k) << (k & 1), (k >> 1) & 1, (k >> 2) & 1;
  for (int k = 8; k < pts.cols(); ++k) pts.col(k) << u(rng), u(rng), u(rng);
  const TriangleMesh hull = ConvexHull(pts);
  EXPECT_EQ(hull.num_vertices(), 8);
  EXPECT_EQ(hull.num_faces(), 12);
  EXPECT_TRUE(AnalyzeTopology(hull).watertight());
  EXPECT_NEAR(SignedVolume(hull), 1.0, 1e-12);
}

TEST(ConvexHull, PointsOnASphereAreAllKept) {
  std::mt19937 rng(11);
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::Matrix3Xd pts(3, 300);
  for (int k = 0; k < pts.cols(); ++k)
    pts.col(k) = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
  const TriangleMesh hull = ConvexHull(pts);
  EXPECT_EQ(hull.num_vertices(), 300);
  EXPECT_EQ(hull.num_faces(), 2 * 300 - 4);
  EXPECT_TRUE(AnalyzeTopology(hull).watertight());
  EXPECT_LE(ConvexityViolation(hull), 1e-12);
  EXPECT_GT(SignedVolume(hull), 0.9 * 4.0 / 3.0 * M_PI);
}

TEST(ConvexHull, RejectsDegenerateInput) {
  EXPECT_THROW(ConvexHull(Eigen::Matrix3Xd::Zero(3, 3)), ArgumentError);
  Eigen::Matrix3Xd flat = Eigen::Matrix3Xd::Random(3, 20);
  flat.row(2).setZero();
  EXPECT_THROW(ConvexHull(flat), ArgumentError);
}

}  // namespace
}  // namespace kg
