#include "runtime/geometry/pose.h"

#include <gtest/gtest.h>

#include <random>

namespace kg {
namespace {

TEST(PoseTest, FrameFromZIsARotationWithThatZ) {
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d z = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    const Eigen::Vector3d hint(g(rng), g(rng), g(rng));
    const Eigen::Matrix3d R = FrameFromZ(z, hint);
    EXPECT_NEAR((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
    EXPECT_NEAR((R.col(2) - z).norm(), 0.0, 1e-12);
  }
  // A hint parallel to z still gives a valid frame.
  const Eigen::Matrix3d R = FrameFromZ(Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitX());
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
}

TEST(PoseTest, CompositionReadsByFrames) {
  const Pose X_WO = MakePose(AxisAngle(Eigen::Vector3d::UnitZ(), 0.3), Eigen::Vector3d(1, 2, 3));
  const Pose X_OG = MakePose(AxisAngle(Eigen::Vector3d::UnitX(), 1.1), Eigen::Vector3d(0, 0, 0.1));
  const Pose X_WG = X_WO * X_OG;
  const Eigen::Vector3d p_G(0.01, 0.02, 0.03);
  EXPECT_NEAR((X_WG * p_G - X_WO * (X_OG * p_G)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(RotationAngle(X_WG.linear(), X_WG.linear()), 0.0, 1e-9);
  EXPECT_NEAR(AngleBetween(Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()), M_PI / 2, 1e-12);
}

}  // namespace
}  // namespace kg
