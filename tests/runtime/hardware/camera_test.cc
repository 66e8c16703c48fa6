#include "runtime/hardware/camera.h"

#include <gtest/gtest.h>

#include <random>

namespace kg {
namespace {

CameraIntrinsics Skewed() {
  CameraIntrinsics k;
  k.fx = 525.0;
  k.fy = 580.0;
  k.cx = 310.2;
  k.cy = 245.7;
  return k;
}

TEST(CameraIntrinsicsTest, ProjectIsThePinholeModel) {
  const CameraIntrinsics k = Skewed();
  const Eigen::Vector2d uv = k.Project(Eigen::Vector3d(0.1, -0.05, 0.8));
  EXPECT_DOUBLE_EQ(uv.x(), 525.0 * 0.1 / 0.8 + 310.2);
  EXPECT_DOUBLE_EQ(uv.y(), 580.0 * -0.05 / 0.8 + 245.7);
  // The optical axis meets the image at the principal point, at any depth.
  EXPECT_TRUE(k.Project(Eigen::Vector3d(0, 0, 2.5)).isApprox(Eigen::Vector2d(k.cx, k.cy)));
}

TEST(CameraIntrinsicsTest, RayIsTheInverseOfProject) {
  const CameraIntrinsics k = Skewed();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, k.width), v(0, k.height), depth(0.3, 4.0);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector2d uv(u(rng), v(rng));
    const Eigen::Vector3d ray_C = k.Ray(uv.x(), uv.y());
    EXPECT_EQ(ray_C.z(), 1.0);
    EXPECT_LT((k.Project(depth(rng) * ray_C) - uv).norm(), 1e-9) << uv.transpose();
  }
}

}  // namespace
}  // namespace kg
