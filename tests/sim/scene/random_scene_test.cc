#include "sim/scene/random_scene.h"

#include <gtest/gtest.h>

#include <cmath>

#include "runtime/common/error.h"
#include "runtime/hardware/camera.h"
#include "sim/scene/camera_placement.h"
#include "sim/scene/table_mesh.h"

namespace kg {
namespace {

// A box object of side `s`, from z = -0.01 to h - 0.01 (so that placing it
// must lift it by 1 cm to stand on the table).
SceneObject BoxObject(const std::string& name, double s, double h) {
  Table t;
  t.height = h - 0.01;
  t.thickness = h;
  t.centre = Eigen::Vector2d::Zero();
  t.size = Eigen::Vector2d(s, s);
  SceneObject o;
  o.name = name;
  o.geometry.mesh = TableMesh(t);
  return o;
}

RandomSceneOptions Options(unsigned seed) {
  RandomSceneOptions o;
  o.X_WB = Translation(Eigen::Vector3d(0, 0, o.table.height));
  o.seed = seed;
  return o;
}

std::vector<SceneObject> Objects() {
  return {BoxObject("a", 0.08, 0.1), BoxObject("b", 0.12, 0.05), BoxObject("c", 0.06, 0.2),
          BoxObject("d", 0.1, 0.1), BoxObject("e", 0.07, 0.12)};
}

TEST(RandomSceneTest, PlacementsRespectReachTableAndClearance) {
  for (unsigned seed = 0; seed < 50; ++seed) {
    const RandomSceneOptions opt = Options(seed);
    const Scene scene = GenerateRandomScene(Objects(), opt);
    ASSERT_EQ(scene.objects.size(), 5u);
    EXPECT_EQ(scene.seed, seed);
    EXPECT_TRUE(scene.X_WC.isApprox(DefaultCameraPose(opt.table, opt.X_WB)));
    for (size_t i = 0; i < scene.objects.size(); ++i) {
      const SceneObject& o = scene.objects[i];
      const TriangleMesh m_W = Transformed(o.geometry.mesh, o.X_WO);
      // Upright, standing on the table top.
      EXPECT_NEAR(o.X_WO.linear().col(2).z(), 1.0, 1e-12);
      EXPECT_NEAR(m_W.vertices.row(2).minCoeff(), opt.table.height, 1e-12);
      const Eigen::Vector2d p = o.X_WO.translation().head<2>();
      const double reach = p.norm();
      EXPECT_GE(reach, opt.reach_min_m);
      EXPECT_LE(reach, opt.reach_max_m);
      // Within the sector about the table direction (+x here).
      EXPECT_LE(std::abs(std::atan2(p.y(), p.x())), opt.max_bearing_rad + 1e-12);
      // In the default camera's view: the footprint centre, 5 cm up, projects into the image.
      const CameraIntrinsics k;
      const Eigen::Vector3d c_C =
          scene.X_WC.inverse() * Eigen::Vector3d(p.x(), p.y(), opt.table.height + 0.05);
      ASSERT_GT(c_C.z(), 0.5);
      const Eigen::Vector2d uv = k.Project(c_C);
      EXPECT_TRUE(uv.x() > 0 && uv.x() < k.width && uv.y() > 0 && uv.y() < k.height)
          << uv.transpose();
      // Every vertex inside the table top, margin kept.
      const Eigen::Vector2d half = 0.5 * opt.table.size;
      for (Eigen::Index v = 0; v < m_W.num_vertices(); ++v) {
        const Eigen::Vector2d q = m_W.vertices.col(v).head<2>() - opt.table.centre;
        EXPECT_LE((q.cwiseAbs() - half).maxCoeff(), -opt.table_margin_m + 1e-12);
      }
      for (size_t j = 0; j < i; ++j) {
        const SceneObject& other = scene.objects[j];
        const TriangleMesh n_W = Transformed(other.geometry.mesh, other.X_WO);
        // Boxes are convex: no vertex of one inside the other, and centres far enough apart.
        for (Eigen::Index v = 0; v < m_W.num_vertices(); ++v) {
          EXPECT_FALSE(IsInside(n_W, m_W.vertices.col(v)));
        }
        const double ri = o.geometry.mesh.vertices.topRows<2>().colwise().norm().maxCoeff();
        const double rj = other.geometry.mesh.vertices.topRows<2>().colwise().norm().maxCoeff();
        EXPECT_GE((p - other.X_WO.translation().head<2>()).norm(),
                  ri + rj + opt.clearance_m - 1e-12);
      }
    }
  }
}

TEST(RandomSceneTest, SeededAndVaried) {
  const Scene a = GenerateRandomScene(Objects(), Options(3));
  const Scene b = GenerateRandomScene(Objects(), Options(3));
  const Scene c = GenerateRandomScene(Objects(), Options(4));
  for (size_t i = 0; i < a.objects.size(); ++i) {
    EXPECT_TRUE(a.objects[i].X_WO.isApprox(b.objects[i].X_WO));
    EXPECT_FALSE(a.objects[i].X_WO.isApprox(c.objects[i].X_WO));
    EXPECT_EQ(a.objects[i].name, Objects()[i].name);
    EXPECT_EQ(a.objects[i].geometry.mesh.num_faces(), 12);
  }
}

TEST(RandomSceneTest, FilterIsHonoured) {
  // Accept only placements with y > 0.
  const Scene s = GenerateRandomScene(
      Objects(), Options(9), [](int, const Pose& X_WO) { return X_WO.translation().y() > 0; });
  for (const SceneObject& o : s.objects) EXPECT_GT(o.X_WO.translation().y(), 0);
}

TEST(RandomSceneTest, FailsClearlyWhenCrowdedOrInvalid) {
  RandomSceneOptions opt = Options(1);
  opt.reach_min_m = 0.4;
  opt.reach_max_m = 0.42;
  opt.max_attempts = 200;
  std::vector<SceneObject> many(30, BoxObject("big", 0.15, 0.1));
  try {
    GenerateRandomScene(many, opt);
    FAIL();
  } catch (const ArgumentError& e) {
    EXPECT_NE(std::string(e.what()).find("could not place object"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("'big'"), std::string::npos);
  }
  opt = Options(1);
  opt.reach_max_m = 0.1;
  EXPECT_THROW(GenerateRandomScene(Objects(), opt), ArgumentError);
  opt = Options(1);
  opt.max_bearing_rad = 0;
  EXPECT_THROW(GenerateRandomScene(Objects(), opt), ArgumentError);
  std::vector<SceneObject> empty(1);
  EXPECT_THROW(GenerateRandomScene(empty, Options(1)), ArgumentError);
}

}  // namespace
}  // namespace kg
