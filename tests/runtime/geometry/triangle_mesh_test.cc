#include "runtime/geometry/triangle_mesh.h"

#include <gtest/gtest.h>

#include "runtime/common/error.h"

namespace kg {
namespace {

// Unit cube [0,1]^3 with outward faces.
TriangleMesh Cube() {
  TriangleMesh m;
  m.vertices.resize(3, 8);
  for (int i = 0; i < 8; ++i)
    m.vertices.col(i) = Eigen::Vector3d(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  const int f[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                        {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  m.faces.resize(3, 12);
  for (int i = 0; i < 12; ++i) m.faces.col(i) = Eigen::Vector3i(f[i][0], f[i][1], f[i][2]);
  return m;
}

TEST(TriangleMeshTest, CubeIsWatertightWithUnitVolume) {
  const TriangleMesh cube = Cube();
  const MeshTopology t = AnalyzeTopology(cube);
  EXPECT_TRUE(t.watertight());
  EXPECT_EQ(t.components, 1);
  EXPECT_EQ(t.degenerate_faces, 0);
  EXPECT_NEAR(SignedVolume(cube), 1.0, 1e-12);
  EXPECT_NEAR(SurfaceArea(cube), 6.0, 1e-12);
  EXPECT_NEAR(BoundingDiagonal(cube), std::sqrt(3.0), 1e-12);
}

TEST(TriangleMeshTest, DetectsHolesFlipsAndNonManifoldEdges) {
  TriangleMesh holed = Cube();
  holed.faces.conservativeResize(3, 11);
  EXPECT_EQ(AnalyzeTopology(holed).boundary_edges, 3);
  EXPECT_FALSE(AnalyzeTopology(holed).watertight());

  TriangleMesh flipped = Cube();
  std::swap(flipped.faces(1, 0), flipped.faces(2, 0));
  EXPECT_GT(AnalyzeTopology(flipped).misoriented_edges, 0);

  TriangleMesh fin = Cube();
  fin.vertices.conservativeResize(3, 9);
  fin.vertices.col(8) = Eigen::Vector3d(0.5, -1, 0);
  fin.faces.conservativeResize(3, 13);
  fin.faces.col(12) = Eigen::Vector3i(0, 1, 8);
  EXPECT_EQ(AnalyzeTopology(fin).non_manifold_edges, 1);

  TriangleMesh degenerate = Cube();
  degenerate.faces.col(0) = Eigen::Vector3i(0, 0, 1);
  EXPECT_EQ(AnalyzeTopology(degenerate).degenerate_faces, 1);

  TriangleMesh bad = Cube();
  bad.faces(0, 0) = 99;
  EXPECT_THROW(AnalyzeTopology(bad), ArgumentError);
}

TEST(TriangleMeshTest, WindingNumberSeparatesInsideFromOutside) {
  const TriangleMesh cube = Cube();
  EXPECT_NEAR(WindingNumber(cube, Eigen::Vector3d(0.5, 0.5, 0.5)), 1.0, 1e-9);
  EXPECT_NEAR(WindingNumber(cube, Eigen::Vector3d(1.5, 0.5, 0.5)), 0.0, 1e-9);
  EXPECT_TRUE(IsInside(cube, Eigen::Vector3d(0.9, 0.1, 0.2)));
  EXPECT_FALSE(IsInside(cube, Eigen::Vector3d(-0.1, 0.1, 0.2)));
}

TEST(TriangleMeshTest, SamplesLieOnTheSurfaceWithOutwardNormals) {
  const TriangleMesh cube = Cube();
  std::mt19937 rng(3);
  const Surflets s = SampleSurface(cube, 2000, rng);
  ASSERT_EQ(s.size(), 2000);
  for (Eigen::Index i = 0; i < s.size(); ++i) {
    const Eigen::Vector3d p = s.points.col(i);
    const double d = std::min({p.x(), p.y(), p.z(), 1 - p.x(), 1 - p.y(), 1 - p.z()});
    EXPECT_NEAR(d, 0.0, 1e-12);
    // The normal points away from the cube centre.
    EXPECT_GT(s.normals.col(i).dot(p - Eigen::Vector3d(0.5, 0.5, 0.5)), 0.0);
    EXPECT_NEAR(s.normals.col(i).norm(), 1.0, 1e-12);
  }
  std::mt19937 rng2(3);
  EXPECT_EQ(SampleSurface(cube, 2000, rng2).points, s.points);
  EXPECT_THROW(SampleSurface(TriangleMesh(), 10, rng), ArgumentError);
}

TEST(TriangleMeshTest, TransformMergeAndScale) {
  const TriangleMesh cube = Cube();
  const Pose X_AB = MakePose(AxisAngle(Eigen::Vector3d(1, 1, 0), 0.7), Eigen::Vector3d(3, 0, 0));
  EXPECT_NEAR(SignedVolume(Transformed(cube, X_AB)), 1.0, 1e-12);
  const TriangleMesh two = Merge({cube, Transformed(cube, Translation(Eigen::Vector3d(5, 0, 0)))});
  EXPECT_EQ(AnalyzeTopology(two).components, 2);
  EXPECT_NEAR(SignedVolume(two), 2.0, 1e-12);
  EXPECT_NEAR(SignedVolume(Scaled(cube, 0.001)), 1e-9, 1e-18);
}

}  // namespace
}  // namespace kg
