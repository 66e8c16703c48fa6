// The mug's cavity is open in physics: MuJoCo collides each convex piece by
// its hull, so a mug made of its convex pieces (not of one hull) lets a small
// sphere dropped over its opening fall to the inside bottom.

#include <gtest/gtest.h>

#include <cmath>

#include "models/kitchenware.h"
#include "runtime/arm/kuka_lwr4.h"
#include "sim/physics/sim_world.h"

namespace kg {
namespace {

// Vertices of a sphere of radius r (the hull MuJoCo builds is the ball).
TriangleMesh SpherePoints(double r) {
  TriangleMesh m;
  const int n_lat = 8, n_lon = 12;
  m.vertices.resize(3, 2 + (n_lat - 1) * n_lon);
  int v = 0;
  m.vertices.col(v++) = Eigen::Vector3d(0, 0, r);
  m.vertices.col(v++) = Eigen::Vector3d(0, 0, -r);
  for (int i = 1; i < n_lat; ++i) {
    const double th = M_PI * i / n_lat;
    for (int j = 0; j < n_lon; ++j) {
      const double ph = 2 * M_PI * j / n_lon;
      m.vertices.col(v++) = r * Eigen::Vector3d(std::sin(th) * std::cos(ph),
                                                std::sin(th) * std::sin(ph), std::cos(th));
    }
  }
  return m;
}

TEST(MugCavityTest, DroppedSphereFallsToTheInsideBottom) {
  const KitchenObject mug = MakeKitchenObject("mug");
  const double radius = 0.01;
  Scene scene;
  scene.X_WB = Translation(Eigen::Vector3d(0.0, 0.0, 0.75));
  SceneObject m;
  m.name = "mug";
  m.X_WO = Translation(Eigen::Vector3d(0.6, 0.2, 0.75));
  m.geometry = mug.collision();
  scene.objects.push_back(m);
  SceneObject ball;
  ball.name = "ball";
  ball.X_WO = Translation(Eigen::Vector3d(0.6, 0.2, 0.75 + mug.height + 0.05));
  ball.geometry.convex_pieces = {SpherePoints(radius)};
  scene.objects.push_back(ball);
  const SimWorldOptions opt;
  SimWorld world(scene, KukaLwr4(opt.gripper.X_GF().inverse()), opt);
  world.StepFor(1.0);
  // Mug: 95 mm tall, 7 mm bottom, 4 mm wall, 82 mm across. For the next
  // second the ball lies (or rolls) on the inside bottom.
  for (int k = 0; k < 20; ++k) {
    world.StepFor(0.05);
    const Eigen::Vector3d p_O = world.ObjectPose(0).inverse() * world.ObjectPose(1).translation();
    ASSERT_NEAR(p_O.z(), 0.007 + radius, 0.003) << "ball at " << p_O.transpose() << " (mug frame)";
    ASSERT_LT(p_O.head<2>().norm(), 0.041 - 0.004 - radius + 0.002)
        << "ball at " << p_O.transpose();
  }
  EXPECT_LT((world.ObjectPose(0).translation() - scene.objects[0].X_WO.translation()).norm(),
            0.003);
  EXPECT_EQ(world.warnings().total(), 0);
}

// Control: the same drop onto the mug made of its single convex hull stops at the rim.
TEST(MugCavityTest, SingleHullWouldCloseTheCavity) {
  const KitchenObject mug = MakeKitchenObject("mug");
  Scene scene;
  scene.X_WB = Translation(Eigen::Vector3d(0.0, 0.0, 0.75));
  SceneObject m;
  m.name = "mug_hull";
  m.X_WO = Translation(Eigen::Vector3d(0.6, 0.2, 0.75));
  m.geometry.convex_pieces = {mug.mesh};
  scene.objects.push_back(m);
  SceneObject ball;
  ball.name = "ball";
  ball.X_WO = Translation(Eigen::Vector3d(0.6, 0.2, 0.75 + mug.height + 0.05));
  ball.geometry.convex_pieces = {SpherePoints(0.01)};
  scene.objects.push_back(ball);
  const SimWorldOptions opt;
  SimWorld world(scene, KukaLwr4(opt.gripper.X_GF().inverse()), opt);
  world.StepFor(1.0);
  const Eigen::Vector3d p_O = world.ObjectPose(0).inverse() * world.ObjectPose(1).translation();
  EXPECT_GT(p_O.z(), mug.height);
}

}  // namespace
}  // namespace kg
