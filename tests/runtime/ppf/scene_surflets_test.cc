#include "runtime/ppf/scene_surflets.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "runtime/common/error.h"

namespace kg {
namespace {

// An organised 100 x 80 view of the plane z = 1 (normal towards the camera:
// -z) with a hole of NaNs, pixel spacing 2 mm.
PointCloud PlaneImage() {
  PointCloud c;
  c.width = 100;
  c.height = 80;
  c.points.resize(3, c.width * c.height);
  for (int v = 0; v < c.height; ++v) {
    for (int u = 0; u < c.width; ++u) {
      const bool hole = u > 40 && u < 50 && v > 30 && v < 40;
      c.points.col(v * c.width + u) =
          hole ? Eigen::Vector3f::Constant(std::nanf(""))
               : Eigen::Vector3f(0.002f * (u - 50), 0.002f * (v - 40), 1.0f);
    }
  }
  return c;
}

TEST(SceneSurflets, OrganisedNormalsFaceTheViewpointAndSkipNaN) {
  const PointCloud c = PlaneImage();
  ScenePrepOptions o;
  o.max_points = 10000;
  ScenePrepWorkspace ws;
  SceneSurflets s;
  const ScenePrepSummary sum = PrepareSceneSurflets(c, nullptr, o, ws, &s);
  EXPECT_EQ(sum.input_points, 8000 - 81);
  EXPECT_EQ(sum.kept_points, s.size());
  EXPECT_EQ(sum.voxel_step, 0.0);  // under the budget: every point
  ASSERT_GT(s.size(), 7000);
  for (int i = 0; i < s.size(); ++i) {
    ASSERT_TRUE(s.point(i).allFinite());
    EXPECT_GT(-s.normal(i).z(), 0.999f);
  }
}

TEST(SceneSurflets, VoxelStepAndBudgetLimitTheSize) {
  const PointCloud c = PlaneImage();
  ScenePrepOptions o;
  ScenePrepWorkspace ws;
  SceneSurflets s;
  o.sampling_step = 0.01;  // 20 x 16 cm plane: about 20 x 16 voxels
  o.min_points = 0;
  PrepareSceneSurflets(c, nullptr, o, ws, &s);
  EXPECT_GT(s.size(), 250);
  EXPECT_LT(s.size(), 400);
  o.sampling_step = 0;
  o.max_points = 1000;
  const ScenePrepSummary sum = PrepareSceneSurflets(c, nullptr, o, ws, &s);
  EXPECT_LE(s.size(), 1000);
  EXPECT_GT(s.size(), 800);
  EXPECT_GT(sum.voxel_step, 0.0);
}

// A step that leaves fewer than min_points is made finer until about that
// many are kept (never more than the budget); an input of no more than
// min_points is kept whole.
TEST(SceneSurflets, MinPointsMakesTheStepFiner) {
  const PointCloud c = PlaneImage();  // 7919 valid points
  ScenePrepOptions o;
  ScenePrepWorkspace ws;
  SceneSurflets s;
  o.sampling_step = 0.01;  // about 320 voxels
  o.min_points = 2000;
  const ScenePrepSummary finer = PrepareSceneSurflets(c, nullptr, o, ws, &s);
  EXPECT_GE(s.size(), 1900);
  EXPECT_LE(s.size(), o.max_points);
  EXPECT_LT(finer.voxel_step, 0.006);
  o.min_points = 1500;
  o.max_points = 1600;  // the floor never breaks the budget
  PrepareSceneSurflets(c, nullptr, o, ws, &s);
  EXPECT_LE(s.size(), 1600);
  EXPECT_GT(s.size(), 1000);
  o.max_points = 9000;
  o.min_points = 8000;  // more than the input holds: every point
  const ScenePrepSummary all = PrepareSceneSurflets(c, nullptr, o, ws, &s);
  EXPECT_EQ(all.voxel_step, 0.0);
  EXPECT_EQ(all.input_points, 8000 - 81);
  EXPECT_GT(s.size(), 7000);
  o.min_points = 9001;
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("min_points"), std::string::npos) << why;
}

TEST(SceneSurflets, UnorganisedCloudsUseTheKdTreeAndIndices) {
  PointCloud c = PlaneImage();
  std::vector<int> indices;
  for (int i = 0; i < c.size(); i += 2) indices.push_back(i);
  c.height = 1;
  c.width = static_cast<int>(c.size());
  ScenePrepOptions o;
  o.viewpoint = Eigen::Vector3f(0, 0, 2);  // behind the plane: normals flip to +z
  ScenePrepWorkspace ws;
  SceneSurflets s;
  PrepareSceneSurflets(c, &indices, o, ws, &s);
  EXPECT_GT(s.size(), 3900);
  EXPECT_LT(s.size(), 4001);
  for (int i = 0; i < s.size(); ++i) EXPECT_GT(s.normal(i).z(), 0.999f);
  indices.push_back(static_cast<int>(c.size()));
  EXPECT_THROW(PrepareSceneSurflets(c, &indices, o, ws, &s), ArgumentError);
}

}  // namespace
}  // namespace kg
