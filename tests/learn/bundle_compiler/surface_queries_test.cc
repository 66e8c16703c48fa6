#include "learn/bundle_compiler/surface_queries.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "models/kitchenware.h"
#include "models/mesh_preparation.h"
#include "tests/testing/test_paths.h"

namespace kg {
namespace {

// A cube of side 0.1 m centred at the origin, outward faces.
TriangleMesh Cube() {
  TriangleMesh m;
  m.vertices.resize(3, 8);
  for (int i = 0; i < 8; ++i)
    m.vertices.col(i) = 0.1 * Eigen::Vector3d(i & 1, (i >> 1) & 1, (i >> 2) & 1).array() - 0.05;
  const int f[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                        {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  m.faces.resize(3, 12);
  for (int i = 0; i < 12; ++i) m.faces.col(i) = Eigen::Vector3i(f[i][0], f[i][1], f[i][2]);
  return m;
}

// The fast path (the nearest face's side) against the reference (the ray
// parity and the distance) at points spread about the surface, within a few
// millimetres of it where the two could disagree.
void ExpectOutsideDistanceMatchesParity(const TriangleMesh& mesh, int points) {
  const SurfaceQueries q(mesh);
  std::mt19937 rng(3);
  const Surflets on = SampleSurface(mesh, points, rng);
  std::uniform_real_distribution<double> offset(-0.004, 0.004);
  int disagree = 0;
  for (Eigen::Index i = 0; i < on.size(); ++i) {
    const Eigen::Vector3d dir = Eigen::Vector3d::Random().normalized();
    const Eigen::Vector3d p = on.points.col(i) + offset(rng) * dir;
    const double reference = q.IsInside(p) ? 0.0 : q.Distance(p);
    if (std::abs(q.OutsideDistance(p) - reference) > 1e-9) ++disagree;
  }
  // The parity test itself errs at a few grazing rays: a handful, not more.
  EXPECT_LE(disagree, points / 500) << disagree << " of " << points;
}

TEST(SurfaceQueries, OutsideDistanceMatchesTheParityTestOnKitchenware) {
  for (const char* name : {"mug", "wine_glass", "plate"})
    ExpectOutsideDistanceMatchesParity(MakeKitchenObject(name).mesh, 4000);
}

TEST(SurfaceQueries, OutsideDistanceMatchesTheParityTestOnRealScans) {
  const std::filesystem::path dir = testing::SharedDir() / "data" / "real" / "meshes";
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << "real meshes not found at " << dir;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    SCOPED_TRACE(entry.path().string());
    ExpectOutsideDistanceMatchesParity(PrepareMesh(entry.path(), {}).mesh, 4000);
  }
}

TEST(SurfaceQueries, OutsideDistanceOfACube) {
  const SurfaceQueries q(Cube());
  EXPECT_DOUBLE_EQ(q.OutsideDistance(Eigen::Vector3d(0.0, 0.0, 0.0)), 0.0);
  EXPECT_NEAR(q.OutsideDistance(Eigen::Vector3d(0.06, 0.0, 0.0)), 0.01, 1e-12);
  EXPECT_NEAR(q.OutsideDistance(Eigen::Vector3d(0.06, 0.06, 0.0)), 0.01 * std::sqrt(2.0), 1e-12);
  EXPECT_DOUBLE_EQ(q.OutsideDistance(Eigen::Vector3d(0.049, 0.049, 0.049)), 0.0);
}

}  // namespace
}  // namespace kg
