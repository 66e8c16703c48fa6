// The random scene generator's default reach region suits the simulated arm:
// with the default arm base (on the table top), a tool pose coming straight
// down onto the table, at grasp heights of shipped objects, has an IK
// solution within the joint limits all over the region, and does not at
// distances the region leaves out.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "runtime/arm/ik_solver.h"
#include "runtime/arm/kuka_lwr4.h"
#include "runtime/grasp/wsg50_geometry.h"
#include "sim/scene/camera_placement.h"
#include "sim/scene/random_scene.h"

namespace kg {
namespace {

// A top-down tool pose (z_G = -z_W) at distance r, bearing phi from the base,
// `height` above the table top, closing along the radial direction.
Pose TopDown(const RandomSceneOptions& o, double r, double phi, double height) {
  const Eigen::Vector2d forward = TableDirection(o.table, o.X_WB);
  const double a = std::atan2(forward.y(), forward.x()) + phi;
  const Eigen::Vector3d radial(std::cos(a), std::sin(a), 0.0);
  Eigen::Matrix3d R;
  R.col(2) = -Eigen::Vector3d::UnitZ();
  R.col(0) = radial;
  R.col(1) = R.col(2).cross(R.col(0));
  const Eigen::Vector3d p_W =
      o.X_WB.translation() + r * radial +
      Eigen::Vector3d(0.0, 0.0, o.table.height - o.X_WB.translation().z() + height);
  return o.X_WB.inverse() * MakePose(R, p_W);
}

class ReachRegionTest : public ::testing::Test {
 protected:
  ReachRegionTest() : arm_(KukaLwr4(Wsg50Geometry().X_GF().inverse())), ik_(ArmKinematics(arm_)) {}
  bool Reachable(double r, double phi, double height) {
    std::mt19937 rng(5);
    return ik_.IsReachable(TopDown(options_, r, phi, height), arm_.home, rng);
  }
  RandomSceneOptions options_;
  ArmModel arm_;
  IkSolver ik_;
};

TEST_F(ReachRegionTest, DefaultBaseStandsOnTheTableTop) {
  EXPECT_NEAR(options_.X_WB.translation().z(), options_.table.height, 1e-12);
  EXPECT_NEAR(Scene().X_WB.translation().z(), Table().height, 1e-12);
}

TEST_F(ReachRegionTest, TopDownGraspsReachableOverTheRegion) {
  for (double height : {0.02, 0.06, 0.12}) {
    for (double phi : {-options_.max_bearing_rad, 0.0, options_.max_bearing_rad}) {
      for (int k = 0; k <= 6; ++k) {
        const double r =
            options_.reach_min_m + (options_.reach_max_m - options_.reach_min_m) * k / 6.0;
        EXPECT_TRUE(Reachable(r, phi, height))
            << "r " << r << " m, bearing " << phi << " rad, " << height << " m above the table";
      }
    }
  }
}

TEST_F(ReachRegionTest, OutsideTheRegionTopDownGraspsFail) {
  EXPECT_FALSE(Reachable(0.35, 0.0, 0.02));
  EXPECT_FALSE(Reachable(0.85, 0.0, 0.02));
}

}  // namespace
}  // namespace kg
