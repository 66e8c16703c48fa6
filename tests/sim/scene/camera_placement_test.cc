#include "sim/scene/camera_placement.h"

#include <gtest/gtest.h>

#include <cmath>

#include "runtime/common/error.h"

namespace kg {
namespace {

TEST(CameraPlacementTest, LookAtPointsTheOpticalAxisAtTheTarget) {
  const Eigen::Vector3d eye(0.1, -0.3, 1.6), target(0.7, 0.2, 0.75);
  const Pose X_WC = LookAt(eye, target);
  EXPECT_TRUE(X_WC.linear().isUnitary(1e-12));
  EXPECT_NEAR(X_WC.linear().determinant(), 1.0, 1e-12);
  EXPECT_TRUE(X_WC.translation().isApprox(eye));
  // The target is on the optical axis, in front of the camera.
  const Eigen::Vector3d p_C = X_WC.inverse() * target;
  EXPECT_NEAR(p_C.x(), 0, 1e-12);
  EXPECT_NEAR(p_C.y(), 0, 1e-12);
  EXPECT_NEAR(p_C.z(), (target - eye).norm(), 1e-12);
  // Image x is horizontal and image y (down) points down in the world.
  EXPECT_NEAR(X_WC.linear().col(0).z(), 0, 1e-12);
  EXPECT_LT(X_WC.linear().col(1).z(), 0);
}

TEST(CameraPlacementTest, LookAtRejectsDegenerateViews) {
  EXPECT_THROW(LookAt(Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(1, 2, 3)), ArgumentError);
  EXPECT_THROW(LookAt(Eigen::Vector3d(0, 0, 2), Eigen::Vector3d(0, 0, 1)), ArgumentError);
}

TEST(CameraPlacementTest, DefaultLooksDownAtTheReachRegionFromAboutOneMetre) {
  Table table;  // centre (0.6, 0), top at 0.75
  const Pose X_WB = Translation(Eigen::Vector3d(0, 0, table.height));
  const Pose X_WC = DefaultCameraPose(table, X_WB);
  const Eigen::Vector3d target(0.55, 0, table.height);
  const Eigen::Vector3d p_C = X_WC.inverse() * target;
  EXPECT_NEAR(p_C.head<2>().norm(), 0, 1e-9);
  EXPECT_NEAR(p_C.z(), std::hypot(0.55, 0.8), 1e-9);
  // From the arm's side: the eye is over the base, looking away from it and down.
  EXPECT_NEAR((X_WC.translation() - Eigen::Vector3d(0, 0, table.height + 0.8)).norm(), 0, 1e-9);
  const Eigen::Vector3d z = X_WC.linear().col(2);
  EXPECT_GT(z.x(), 0);
  EXPECT_LT(z.z(), 0);
}

}  // namespace
}  // namespace kg
