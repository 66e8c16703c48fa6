// The shipped kitchenware: closed, manifold, outward meshes with the volumes
// of their analytic solids, in the object frame the rest of kgrasp assumes.

#include "models/kitchenware.h"

#include <gtest/gtest.h>

#include <set>

#include "runtime/common/error.h"

namespace kg {
namespace {

class EveryObject : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryObject, IsAClosedManifoldOutwardMesh) {
  const KitchenObject obj = MakeKitchenObject(GetParam());
  const MeshTopology t = AnalyzeTopology(obj.mesh);
  EXPECT_GT(t.triangles, 1000);
  EXPECT_EQ(t.boundary_edges, 0);
  EXPECT_EQ(t.non_manifold_edges, 0);
  EXPECT_EQ(t.misoriented_edges, 0);
  EXPECT_EQ(t.degenerate_faces, 0);
  EXPECT_EQ(t.unused_vertices, 0);
  EXPECT_EQ(t.components, 1);
  EXPECT_TRUE(t.watertight());
  // Outward: positive volume, and a point on the axis just above the bottom is
  // inside for solid bottoms.
  EXPECT_GT(SignedVolume(obj.mesh), 0.0);
  EXPECT_TRUE(IsInside(obj.mesh, Eigen::Vector3d(0.0, 0.0, 0.002)));
}

TEST_P(EveryObject, VolumeWithinOnePercentOfAnalytic) {
  const KitchenObject obj = MakeKitchenObject(GetParam());
  ASSERT_GT(obj.analytic_volume, 0.0);
  EXPECT_NEAR(SignedVolume(obj.mesh) / obj.analytic_volume, 1.0, 0.01);
}

TEST_P(EveryObject, StandsOnTheOriginWithItsAxisOnZ) {
  const KitchenObject obj = MakeKitchenObject(GetParam());
  const Eigen::AlignedBox3d box = BoundingBox(obj.mesh);
  EXPECT_NEAR(box.min().z(), 0.0, 1e-12);
  EXPECT_NEAR(box.max().z(), obj.height, 1e-12);
  // The body of revolution spans [-R, R] in y (the mug's handle is on +x).
  EXPECT_NEAR(box.max().y(), -box.min().y(), 1e-9);
  EXPECT_NEAR(box.max().y() - box.min().y(), obj.nominal_diameter, 0.01 * obj.nominal_diameter);
  // Real kitchenware sizes.
  EXPECT_GT(obj.nominal_diameter, 0.05);
  EXPECT_LT(obj.nominal_diameter, 0.3);
  EXPECT_GT(obj.height, 0.015);
  EXPECT_LT(obj.height, 0.25);
}

TEST_P(EveryObject, CavityProbesAreOutsideTheSolid) {
  const KitchenObject obj = MakeKitchenObject(GetParam());
  for (const Eigen::Vector3d& p : obj.cavity_probes) {
    EXPECT_FALSE(IsInside(obj.mesh, p)) << p.transpose();
    EXPECT_LT(p.z(), obj.height);
  }
}

TEST_P(EveryObject, IsDeterministicWithASpecHash) {
  const KitchenObject a = MakeKitchenObject(GetParam());
  const KitchenObject b = MakeKitchenObject(GetParam());
  EXPECT_EQ(a.mesh.vertices, b.mesh.vertices);
  EXPECT_EQ(a.mesh.faces, b.mesh.faces);
  ASSERT_EQ(a.convex_pieces.size(), b.convex_pieces.size());
  for (size_t k = 0; k < a.convex_pieces.size(); ++k)
    EXPECT_EQ(a.convex_pieces[k].vertices, b.convex_pieces[k].vertices);
  EXPECT_EQ(a.spec_hash, b.spec_hash);
  EXPECT_EQ(a.spec_hash.size(), 16u);
  EXPECT_NE(a.spec_json.find("\"generator_version\""), std::string::npos);
  EXPECT_FALSE(a.description.empty());
  EXPECT_FALSE(a.symmetry_note.empty());
}

INSTANTIATE_TEST_SUITE_P(Kitchenware, EveryObject, ::testing::ValuesIn(KitchenwareNames()),
                         [](const auto& info) { return info.param; });

TEST(Kitchenware, CatalogueHasTheSixObjects) {
  EXPECT_EQ(KitchenwareNames(), (std::vector<std::string>{"mug", "wine_glass", "soda_can",
                                                          "tapered_cup", "bowl", "plate"}));
}

TEST(Kitchenware, SpecHashesDiffer) {
  std::set<std::string> hashes;
  for (const auto& n : KitchenwareNames()) hashes.insert(MakeKitchenObject(n).spec_hash);
  EXPECT_EQ(hashes.size(), KitchenwareNames().size());
}

TEST(Kitchenware, UnknownNameListsTheValidOnes) {
  try {
    MakeKitchenObject("teapot");
    FAIL() << "expected kg::ArgumentError";
  } catch (const ArgumentError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("teapot"), std::string::npos) << what;
    EXPECT_NE(what.find("wine_glass"), std::string::npos) << what;
  }
}

TEST(Kitchenware, MugHandleIsOneSurfaceWithAHole) {
  const KitchenObject mug = MakeKitchenObject("mug");
  const MeshTopology t = AnalyzeTopology(mug.mesh);
  // Euler characteristic V - E + F = 2 - 2 g: genus 1 for the handle's hole.
  const std::int64_t edges = 3 * t.triangles / 2;
  EXPECT_EQ(t.vertices - edges + t.triangles, 0);
  const Eigen::AlignedBox3d box = BoundingBox(mug.mesh);
  EXPECT_GT(box.max().x(), 0.5 * mug.nominal_diameter + 0.02);  // the handle sticks out on +x
  EXPECT_NEAR(box.min().x(), -0.5 * mug.nominal_diameter, 1e-9);
  // The finger hole between the handle and the wall is empty; the handle is solid.
  EXPECT_FALSE(IsInside(mug.mesh, Eigen::Vector3d(0.041 + 0.01, 0.0, 0.05)));
  EXPECT_TRUE(IsInside(mug.mesh, Eigen::Vector3d(0.041 + 0.024, 0.0, 0.05)));
  EXPECT_EQ(mug.symmetry, Symmetry::kContinuousZ);
}

TEST(Kitchenware, GlassAndWallsAreHollow) {
  // A point in the wall is inside; one just inside the wall is not.
  const KitchenObject cup = MakeKitchenObject("tapered_cup");
  EXPECT_TRUE(IsInside(cup.mesh, Eigen::Vector3d(0.04 - 0.00125, 0.0, 0.0999)));
  EXPECT_FALSE(IsInside(cup.mesh, Eigen::Vector3d(0.04 - 0.004, 0.0, 0.099)));
  const KitchenObject glass = MakeKitchenObject("wine_glass");
  EXPECT_TRUE(IsInside(glass.mesh, Eigen::Vector3d(0.0, 0.0, 0.04)));  // the stem
  EXPECT_FALSE(IsInside(glass.mesh, Eigen::Vector3d(0.01, 0.0, 0.04)));
}

}  // namespace
}  // namespace kg
