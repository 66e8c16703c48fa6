#include "sim/scene/object_ahead_scene.h"

#include <gtest/gtest.h>

#include "runtime/common/error.h"

namespace kg {
namespace {

TEST(ObjectAheadScene, TheObjectStandsOnTheTableAheadOfTheArm) {
  const Scene s = ObjectAheadScene("cup", 0.65);
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.objects[0].name, "cup");
  const Eigen::Vector3d p = s.objects[0].X_WO.translation() - s.X_WB.translation();
  EXPECT_NEAR(p.head<2>().norm(), 0.65, 1e-12);
  EXPECT_NEAR(s.objects[0].X_WO.translation().z(), s.table.height, 1e-12);
  EXPECT_TRUE(s.objects[0].X_WO.linear().isIdentity(1e-12));
  // Towards the table's centre, i.e. over the table.
  EXPECT_GT(p.head<2>().dot(s.table.centre - s.X_WB.translation().head<2>()), 0.0);
}

TEST(ObjectAheadScene, RefusesADistanceOffTheTable) {
  EXPECT_THROW(ObjectAheadScene("cup", 1.5), ArgumentError);
  EXPECT_THROW(ObjectAheadScene("", 0.65), ArgumentError);
}

}  // namespace
}  // namespace kg
