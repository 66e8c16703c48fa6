#include "runtime/grasp/lift_rule.h"

#include <gtest/gtest.h>

#include "models/kitchenware.h"
#include "runtime/common/error.h"

namespace kg {
namespace {

TEST(LiftRuleTest, SwingRadiusIsTheFarthestVertex) {
  CollisionGeometry g;
  g.mesh.vertices.resize(3, 3);
  g.mesh.vertices << 0.0, 0.3, 0.0,  // columns: (0, 0, 0), (0.3, 0, 0.4), (0, 0.1, 0.4)
      0.0, 0.0, 0.1,                 //
      0.0, 0.4, 0.4;
  EXPECT_DOUBLE_EQ(SwingRadius(g, Eigen::Vector3d::Zero()), 0.5);
  EXPECT_DOUBLE_EQ(SwingRadius(g, Eigen::Vector3d(0.3, 0.0, 0.4)), 0.5);
}

TEST(LiftRuleTest, EmptyMeshIsAnError) {
  EXPECT_THROW(SwingRadius(CollisionGeometry(), Eigen::Vector3d::Zero()), ArgumentError);
}

TEST(LiftRuleTest, CompactObjectsGetTheMinimumAndAPlateHangsClear) {
  const LiftRule rule;
  // A grasp 70 mm up an object reaching 60 mm from it: the minimum.
  EXPECT_DOUBLE_EQ(LiftHeight(rule, 0.06, 0.07), rule.min_height);
  // The shipped plate pinched at its rim (130 mm out, 15 mm up): it can hang
  // 260 mm below the fingers, so the lift clears that and the clearance.
  const KitchenObject plate = MakeKitchenObject("plate");
  const Eigen::Vector3d rim(0.125, 0.0, 0.015);
  const double r = SwingRadius(plate.collision(), rim);
  EXPECT_GT(r, 0.24);
  EXPECT_LT(r, 0.27);
  EXPECT_DOUBLE_EQ(LiftHeight(rule, r, rim.z()), r - rim.z() + rule.swing_clearance);
}

TEST(LiftRuleTest, Validation) {
  std::string why;
  EXPECT_TRUE(LiftRule().IsValid(&why));
  EXPECT_FALSE((LiftRule{0.0, 0.02}).IsValid(&why));
  EXPECT_FALSE((LiftRule{0.1, -0.01}).IsValid(&why));
  EXPECT_FALSE(why.empty());
}

}  // namespace
}  // namespace kg
