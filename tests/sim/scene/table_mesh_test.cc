#include "sim/scene/table_mesh.h"

#include <gtest/gtest.h>

#include "runtime/common/error.h"

namespace kg {
namespace {

TEST(TableMeshTest, ClosedOutwardBoxWithTheTopAtTableHeight) {
  Table t;
  t.height = 0.7;
  t.centre = Eigen::Vector2d(0.5, -0.1);
  t.size = Eigen::Vector2d(1.0, 0.6);
  t.thickness = 0.05;
  const TriangleMesh mesh = TableMesh(t);
  EXPECT_EQ(mesh.num_faces(), 12);
  EXPECT_TRUE(AnalyzeTopology(mesh).watertight());
  EXPECT_NEAR(SignedVolume(mesh), 1.0 * 0.6 * 0.05, 1e-12);
  const Eigen::AlignedBox3d box = BoundingBox(mesh);
  EXPECT_TRUE(box.min().isApprox(Eigen::Vector3d(0.0, -0.4, 0.65)));
  EXPECT_TRUE(box.max().isApprox(Eigen::Vector3d(1.0, 0.2, 0.7)));
  EXPECT_TRUE(IsInside(mesh, Eigen::Vector3d(0.5, -0.1, 0.68)));
  EXPECT_FALSE(IsInside(mesh, Eigen::Vector3d(0.5, -0.1, 0.71)));
}

TEST(TableMeshTest, RejectsDegenerateTables) {
  Table t;
  t.thickness = 0;
  EXPECT_THROW(TableMesh(t), ArgumentError);
  t = Table{};
  t.size.x() = -1;
  EXPECT_THROW(TableMesh(t), ArgumentError);
}

}  // namespace
}  // namespace kg
