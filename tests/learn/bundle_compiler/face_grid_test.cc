#include "learn/bundle_compiler/face_grid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "runtime/common/error.h"

namespace kg {
namespace {

TriangleMesh OneTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                         const Eigen::Vector3d& c) {
  TriangleMesh m;
  m.vertices.resize(3, 3);
  m.vertices << a, b, c;
  m.faces = Eigen::Matrix3Xi(3, 1);
  m.faces.col(0) = Eigen::Vector3i(0, 1, 2);
  return m;
}

// Every point of the triangle lies within spacing / sqrt(2) of a grid point
// (against many random points of it), long slivers included.
TEST(FaceGrid, EveryPointOfTheFaceIsNearAGridPoint) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double spacing = 0.001;
  for (const TriangleMesh& t : {OneTriangle({0, 0, 0}, {0.01, 0, 0}, {0.003, 0.007, 0.002}),
                                OneTriangle({0, 0, 0}, {0.03, 0, 0}, {0.015, 0.0002, 0})}) {
    std::vector<Eigen::Vector3d> grid;
    VisitTriangleGrid(t.corner(0, 0), t.corner(0, 1), t.corner(0, 2), spacing,
                      [&](const Eigen::Vector3d& p) { grid.push_back(p); });
    for (int i = 0; i < 2000; ++i) {
      double r1 = u(rng), r2 = u(rng);
      if (r1 + r2 > 1) r1 = 1 - r1, r2 = 1 - r2;
      const Eigen::Vector3d p = t.corner(0, 0) + r1 * (t.corner(0, 1) - t.corner(0, 0)) +
                                r2 * (t.corner(0, 2) - t.corner(0, 0));
      double nearest = INFINITY;
      for (const Eigen::Vector3d& g : grid) nearest = std::min(nearest, (g - p).norm());
      EXPECT_LE(nearest, spacing / std::sqrt(2.0) + 1e-12);
    }
  }
}

// The bound holds for a 1-Lipschitz function whose peak falls between grid
// points, and the fine grid is used only where the coarse one comes near the
// threshold.
TEST(FaceGrid, TheBoundHoldsAndTheFineGridIsUsedOnlyNearTheThreshold) {
  const TriangleMesh t = OneTriangle({0, 0, 0}, {0.02, 0, 0}, {0, 0.02, 0});
  const Eigen::Vector3d peak(0.00537, 0.00411, 0);
  auto fn = [&](const Eigen::Vector3d& p) { return std::max(0.0, 0.003 - (p - peak).norm()); };
  const FaceMax coarse = LipschitzFaceMax(t, fn, 0.002, 0.002, 1.0, INFINITY);
  EXPECT_LE(0.003, coarse.bound);
  EXPECT_LE(coarse.found, 0.003);
  const FaceMax fine = LipschitzFaceMax(t, fn, 0.002, 0.0002, 0.0, INFINITY);
  EXPECT_LE(0.003, fine.bound);
  EXPECT_LT(fine.bound, coarse.bound);
  EXPECT_NEAR(fine.found, 0.003, 0.0002 / std::sqrt(2.0));
  EXPECT_GT(fine.points, coarse.points);
  EXPECT_NEAR((fine.argmax - peak).norm(), 0.0, 0.0002);
  const FaceMax not_refined = LipschitzFaceMax(t, fn, 0.002, 0.0002, 1.0, INFINITY);
  EXPECT_EQ(not_refined.points, coarse.points);
  EXPECT_THROW(LipschitzFaceMax(t, fn, 0.001, 0.002, 0, 1), ArgumentError);
}

// Skipping the grid points that the last value evaluated bounds finds the
// same largest value as evaluating every point (brute force over both
// grids), for a signed distance (negative inside) whose peak lies between
// grid points, and evaluates far fewer points.
TEST(FaceGrid, SkippingBoundedPointsFindsWhatEveryPointFinds) {
  const TriangleMesh t = OneTriangle({0, 0, 0}, {0.03, 0, 0}, {0.004, 0.025, 0.003});
  const Eigen::Vector3d peak(0.00737, 0.00611, 0.0021);
  // 1-Lipschitz, signed: positive within 2.5 mm of the peak, negative beyond.
  auto fn = [&](const Eigen::Vector3d& p) { return 0.0025 - (p - peak).norm(); };
  for (const double refine_above : {0.0, 1.0}) {
    const FaceMax fast = LipschitzFaceMax(t, fn, 0.0008, 0.00025, refine_above, INFINITY);
    double brute = 0.0;
    int every = 0;
    auto visit = [&](const Eigen::Vector3d& p) {
      brute = std::max(brute, fn(p));
      ++every;
    };
    VisitTriangleGrid(t.corner(0, 0), t.corner(0, 1), t.corner(0, 2), 0.0008, visit);
    if (refine_above == 0.0)
      VisitTriangleGrid(t.corner(0, 0), t.corner(0, 1), t.corner(0, 2), 0.00025, visit);
    EXPECT_DOUBLE_EQ(fast.found, brute) << "refine_above " << refine_above;
    EXPECT_EQ(fast.points + fast.skipped, every);
    EXPECT_LT(fast.points, every / 2) << "refine_above " << refine_above;
  }
}

}  // namespace
}  // namespace kg
