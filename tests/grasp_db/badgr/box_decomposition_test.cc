// BADGr decomposition: a box stays one box, an L splits into its two bars,
// results are deterministic for a seed.

#include "grasp_db/badgr/box_decomposition.h"

#include <gtest/gtest.h>

#include "runtime/common/error.h"
#include "tests/testing/grasp_test_shapes.h"

namespace kg {
namespace {

BoxDecomposition Decompose(const TriangleMesh& mesh, const BoxDecompositionOptions& options = {},
                           unsigned seed = 1) {
  std::mt19937 rng(seed);
  return DecomposeIntoBoxes(mesh, options, rng);
}

TEST(BoxDecomposition, ABoxIsOneBox) {
  const TriangleMesh box =
      testing::BoxMesh(Eigen::Vector3d(0.01, 0.0, 0.04), Eigen::Vector3d(0.03, 0.02, 0.04));
  const BoxDecomposition d = Decompose(box);
  ASSERT_EQ(d.boxes.size(), 1u);
  EXPECT_NEAR(d.boxes[0].volume(), 8 * 0.03 * 0.02 * 0.04, 0.02 * 8 * 0.03 * 0.02 * 0.04);
}

TEST(BoxDecomposition, AnLShapeIsTwoBoxes) {
  const double arm = 0.10, t = 0.025, depth = 0.03;
  const TriangleMesh l = testing::LShapeMesh(arm, t, depth);
  const BoxDecomposition d = Decompose(l);
  ASSERT_EQ(d.boxes.size(), 2u);
  EXPECT_EQ(d.splits_accepted, 1);
  // Together the two boxes approximate the L's volume, well below its bounding box.
  const double l_volume = (2 * arm * t - t * t) * depth;
  EXPECT_LT(d.total_volume, 1.15 * l_volume);
  EXPECT_GT(d.total_volume, 0.99 * l_volume);
  // One box per bar: the long sides along x and y.
  int along_x = 0, along_y = 0;
  for (const OrientedBox& b : d.boxes) {
    int longest = 0;
    b.half_extents.maxCoeff(&longest);
    const Eigen::Vector3d axis = b.axis(longest).cwiseAbs();
    along_x += axis.x() > 0.99;
    along_y += axis.y() > 0.99;
    EXPECT_GT(2 * b.half_extents.maxCoeff(), 0.7 * arm);
  }
  EXPECT_EQ(along_x, 1);
  EXPECT_EQ(along_y, 1);
  for (int b : d.point_box) EXPECT_TRUE(b == 0 || b == 1);
}

TEST(BoxDecomposition, DeterministicForASeed) {
  const TriangleMesh l = testing::LShapeMesh(0.1, 0.02, 0.03);
  const BoxDecomposition a = Decompose(l, {}, 5), b = Decompose(l, {}, 5);
  ASSERT_EQ(a.boxes.size(), b.boxes.size());
  for (size_t i = 0; i < a.boxes.size(); ++i) {
    EXPECT_TRUE(a.boxes[i].X_FB.isApprox(b.boxes[i].X_FB, 0.0));
    EXPECT_EQ(a.boxes[i].half_extents, b.boxes[i].half_extents);
  }
}

TEST(BoxDecomposition, GainOptionControlsSplitting) {
  const TriangleMesh l = testing::LShapeMesh(0.1, 0.025, 0.03);
  BoxDecompositionOptions o;
  o.max_gain = 0.3;  // demands a 70% volume reduction, which no cut of the L gives
  EXPECT_EQ(Decompose(l, o).boxes.size(), 1u);
  o.max_gain = 0.99;
  o.min_points = 3000;  // more than either side can keep
  EXPECT_EQ(Decompose(l, o).boxes.size(), 1u);
}

TEST(BoxDecomposition, RejectsBadOptions) {
  const TriangleMesh box =
      testing::BoxMesh(Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(0.01));
  BoxDecompositionOptions o;
  o.max_gain = 1.5;
  EXPECT_THROW(Decompose(box, o), ArgumentError);
  o = {};
  o.cut.grid_cells = 1;
  EXPECT_THROW(Decompose(box, o), ArgumentError);
  EXPECT_THROW(Decompose(TriangleMesh{}), ArgumentError);
}

}  // namespace
}  // namespace kg
