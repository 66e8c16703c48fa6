#include "runtime/raycast/ray_caster.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "runtime/common/error.h"
#include "sim/scene/table_mesh.h"

namespace kg {
namespace {

// A box from z = 0 to `h`, side `s`, centred on the z axis.
TriangleMesh Box(double s, double h) {
  Table t;
  t.height = h;
  t.thickness = h;
  t.centre = Eigen::Vector2d::Zero();
  t.size = Eigen::Vector2d(s, s);
  return TableMesh(t);
}

// Moeller-Trumbore over every face of `mesh_W`: the nearest t >= 0, or +inf.
double BruteForceT(const TriangleMesh& mesh_W, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  double best = std::numeric_limits<double>::infinity();
  for (Eigen::Index f = 0; f < mesh_W.num_faces(); ++f) {
    const Eigen::Vector3d a = mesh_W.corner(f, 0), e1 = mesh_W.corner(f, 1) - a,
                          e2 = mesh_W.corner(f, 2) - a;
    const Eigen::Vector3d p = d.cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < 1e-14) continue;
    const Eigen::Vector3d s = o - a;
    const double u = s.dot(p) / det;
    const Eigen::Vector3d q = s.cross(e1);
    const double v = d.dot(q) / det;
    const double t = e2.dot(q) / det;
    if (u >= 0 && v >= 0 && u + v <= 1 && t >= 0) best = std::min(best, t);
  }
  return best;
}

Pose RandomPose(std::mt19937& rng) {
  std::uniform_real_distribution<double> pos(-0.3, 0.3);
  std::normal_distribution<double> g;
  const Eigen::Quaterniond q(g(rng), g(rng), g(rng), g(rng));
  return MakePose(q.normalized().toRotationMatrix(), Eigen::Vector3d(pos(rng), pos(rng), pos(rng)));
}

TEST(RayCasterTest, MatchesBruteForceAtRandomPoses) {
  std::mt19937 rng(7);
  const TriangleMesh box_a = Box(0.2, 0.1), box_b = Box(0.05, 0.3);
  RayCaster caster;
  Pose X_WA = RandomPose(rng), X_WB = RandomPose(rng);
  const int a = caster.AddMesh(box_a, X_WA);
  const int b = caster.AddMesh(box_b, X_WB);
  EXPECT_EQ(a, 0);
  EXPECT_EQ(b, 1);
  caster.Commit();
  std::uniform_real_distribution<double> target(-0.4, 0.4);
  int hits = 0;
  for (int round = 0; round < 3; ++round) {
    const TriangleMesh a_W = Transformed(box_a, X_WA), b_W = Transformed(box_b, X_WB);
    for (int i = 0; i < 500; ++i) {
      const Eigen::Vector3d o(0.1 * target(rng), 0.1 * target(rng), 2.0);
      // Aim near one box's origin so that most rays hit something.
      const Eigen::Vector3d aim = (i % 2 ? X_WA : X_WB).translation();
      const Eigen::Vector3d d = aim + 0.3 * Eigen::Vector3d(target(rng), target(rng), 0) - o;
      const double ta = BruteForceT(a_W, o, d), tb = BruteForceT(b_W, o, d);
      const RayHit h = caster.Cast(o.cast<float>(), d.cast<float>());
      if (std::isinf(ta) && std::isinf(tb)) {
        EXPECT_FALSE(h.hit());
        continue;
      }
      ASSERT_TRUE(h.hit());
      ++hits;
      const double expect = std::min(ta, tb);
      EXPECT_NEAR(h.t, expect, 1e-5);
      EXPECT_EQ(h.mesh, ta < tb ? a : b);
      // The reported normal is the hit face's outward normal in the world.
      const TriangleMesh& hit_W = ta < tb ? a_W : b_W;
      const Eigen::Vector3d n = hit_W.face_cross(h.face).normalized();
      EXPECT_NEAR((h.n_W.cast<double>() - n).norm(), 0, 1e-5);
    }
    X_WA = RandomPose(rng);
    X_WB = RandomPose(rng);
    caster.SetPose(a, X_WA);
    caster.SetPose(b, X_WB);
    caster.Commit();
  }
  EXPECT_GT(hits, 500);
}

TEST(RayCasterTest, FanMatchesSingleRays) {
  RayCaster caster;
  caster.AddMesh(Box(0.3, 0.2), Translation(Eigen::Vector3d(0, 0, -1)));
  caster.Commit();
  const int n = 37;  // not a multiple of the packet size
  Eigen::Matrix3Xf dirs(3, n);
  for (int i = 0; i < n; ++i) dirs.col(i) << -0.2f + 0.011f * i, 0.03f, -1.0f;
  std::vector<RayHit> fan(n);
  const Eigen::Vector3f origin(0, 0, 0.5f);
  caster.CastFan(origin, dirs.data(), n, fan.data());
  int hits = 0;
  for (int i = 0; i < n; ++i) {
    const RayHit one = caster.Cast(origin, dirs.col(i));
    EXPECT_EQ(fan[i].mesh, one.mesh) << i;
    EXPECT_EQ(fan[i].face, one.face) << i;
    if (one.hit()) {
      EXPECT_FLOAT_EQ(fan[i].t, one.t) << i;
      ++hits;
    }
  }
  EXPECT_GT(hits, 10);
  EXPECT_LT(hits, n);
}

TEST(RayCasterTest, RejectsBadUse) {
  RayCaster caster;
  EXPECT_THROW(caster.AddMesh(TriangleMesh{}, Pose::Identity()), ArgumentError);
  TriangleMesh bad = Box(0.1, 0.1);
  bad.faces(0, 0) = 99;
  EXPECT_THROW(caster.AddMesh(bad, Pose::Identity()), ArgumentError);
  const int id = caster.AddMesh(Box(0.1, 0.1), Pose::Identity());
  EXPECT_THROW(caster.Cast(Eigen::Vector3f(0, 0, 1), Eigen::Vector3f(0, 0, -1)), ArgumentError);
  caster.Commit();
  EXPECT_TRUE(caster.Cast(Eigen::Vector3f(0, 0, 1), Eigen::Vector3f(0, 0, -1)).hit());
  EXPECT_THROW(caster.SetPose(id + 1, Pose::Identity()), ArgumentError);
}

}  // namespace
}  // namespace kg
