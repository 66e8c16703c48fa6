// Minimum-volume box: 2-D hull and rectangle against brute force, the 3-D box
// against a brute-force search over random rotations.

#include "grasp_db/mvbb/min_volume_box.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "grasp_db/mvbb/convex_hull_2d.h"
#include "runtime/common/error.h"

namespace kg {
namespace {

Eigen::Matrix3d RandomRotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
}

TEST(ConvexHull2d, SquareWithInteriorAndCollinearPoints) {
  std::vector<Eigen::Vector2d> pts = {{0, 0}, {1, 0}, {2, 0},     {2, 2},
                                      {0, 2}, {1, 1}, {0.5, 1.5}, {2, 1}};
  const auto hull = ConvexHull(pts);
  ASSERT_EQ(hull.size(), 4u);
  EXPECT_NEAR(PolygonArea(hull), 4.0, 1e-12);
}

TEST(MinAreaRectangle, MatchesBruteForceOverAngles) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<Eigen::Vector2d> pts;
    const double sx = 0.2 + std::abs(u(rng)), sy = 0.2 + std::abs(u(rng));
    for (int i = 0; i < 40; ++i) pts.emplace_back(sx * u(rng), sy * u(rng));
    const auto hull = ConvexHull(pts);
    const Rectangle2d rect = MinAreaRectangle(hull);
    double brute = INFINITY;
    for (int k = 0; k < 20000; ++k) {
      const double a = M_PI * k / 20000.0;
      const Eigen::Vector2d e(std::cos(a), std::sin(a)), f(-std::sin(a), std::cos(a));
      double umin = INFINITY, umax = -INFINITY, vmin = INFINITY, vmax = -INFINITY;
      for (const auto& p : pts) {
        umin = std::min(umin, p.dot(e));
        umax = std::max(umax, p.dot(e));
        vmin = std::min(vmin, p.dot(f));
        vmax = std::max(vmax, p.dot(f));
      }
      brute = std::min(brute, (umax - umin) * (vmax - vmin));
    }
    EXPECT_LE(rect.area(), brute * (1.0 + 1e-9)) << "trial " << trial;
    EXPECT_GE(rect.area(), brute * (1.0 - 1e-3)) << "trial " << trial;
    const Eigen::Vector2d v(-rect.axis_u.y(), rect.axis_u.x());
    for (const auto& p : pts) {
      EXPECT_LE(std::abs((p - rect.center).dot(rect.axis_u)), rect.half_extents.x() + 1e-12);
      EXPECT_LE(std::abs((p - rect.center).dot(v)), rect.half_extents.y() + 1e-12);
    }
  }
}

TEST(MinVolumeBox, WithinFivePercentOfBruteForceOnRandomSets) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 6; ++trial) {
    // Anisotropic random sets in a random orientation.
    const Eigen::Vector3d scale(1.0, 0.3 + 0.6 * std::abs(u(rng)), 0.1 + 0.5 * std::abs(u(rng)));
    const Eigen::Matrix3d R = RandomRotation(rng);
    Eigen::Matrix3Xd pts(3, 50);
    for (int i = 0; i < pts.cols(); ++i)
      pts.col(i) = R * Eigen::Vector3d(u(rng), u(rng), u(rng)).cwiseProduct(scale);

    const OrientedBox box = MinVolumeBox(pts);
    for (int i = 0; i < pts.cols(); ++i)
      EXPECT_TRUE(box.Contains(pts.col(i), 1e-9)) << "point " << i;

    double brute = INFINITY;
    for (int k = 0; k < 100000; ++k)
      brute = std::min(brute, VolumeAlongAxes(pts, RandomRotation(rng)));
    const double ratio = box.volume() / brute;
    RecordProperty("ratio_" + std::to_string(trial), std::to_string(ratio));
    EXPECT_LE(ratio, 1.05) << "trial " << trial << ": box " << box.volume() << " brute " << brute;
    EXPECT_NEAR(box.X_FB.linear().determinant(), 1.0, 1e-9);
  }
}

TEST(MinVolumeBox, RecoversARotatedBoxFromItsSurface) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::Vector3d h(0.05, 0.02, 0.008);
  const Eigen::Matrix3d R = RandomRotation(rng);
  Eigen::Matrix3Xd pts(3, 2000);
  for (int i = 0; i < pts.cols(); ++i) {
    Eigen::Vector3d q(u(rng), u(rng), u(rng));
    q[i % 3] = (i % 2) ? 1.0 : -1.0;  // on a face
    pts.col(i) = R * q.cwiseProduct(h) + Eigen::Vector3d(0.1, -0.2, 0.3);
  }
  const OrientedBox box = MinVolumeBox(pts);
  EXPECT_NEAR(box.volume(), 8.0 * h.prod(), 0.01 * 8.0 * h.prod());
  EXPECT_NEAR((box.center() - Eigen::Vector3d(0.1, -0.2, 0.3)).norm(), 0.0, 1e-3);
}

TEST(MinVolumeBox, RejectsBadInput) {
  EXPECT_THROW(MinVolumeBox(Eigen::Matrix3Xd(3, 0)), ArgumentError);
  Eigen::Matrix3Xd bad = Eigen::Matrix3Xd::Zero(3, 4);
  bad(1, 2) = NAN;
  EXPECT_THROW(MinVolumeBox(bad), ArgumentError);
  MinVolumeBoxOptions o;
  o.directions = 0;
  EXPECT_THROW(MinVolumeBox(Eigen::Matrix3Xd::Zero(3, 4), o), ArgumentError);
}

TEST(MinVolumeBox, DegenerateSetsGiveFlatBoxes) {
  Eigen::Matrix3Xd planar(3, 4);
  planar << 0, 1, 1, 0, 0, 0, 1, 1, 0, 0, 0, 0;
  const OrientedBox box = MinVolumeBox(planar);
  EXPECT_NEAR(box.volume(), 0.0, 1e-12);
  EXPECT_NEAR(box.half_extents.maxCoeff(), 0.5, 1e-9);
  const OrientedBox one = MinVolumeBox(Eigen::Matrix3Xd::Ones(3, 1));
  EXPECT_NEAR(one.half_extents.norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace kg
