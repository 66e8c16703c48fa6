// Grasp quality: contacts of closing fingers, the antipodal test against the
// friction cone, the robust score.

#include "grasp_db/quality/grasp_quality.h"

#include <gtest/gtest.h>

#include <cmath>

#include "runtime/common/error.h"
#include "tests/testing/grasp_test_shapes.h"

namespace kg {
namespace {

// Tool pose approaching straight down (-z_O), fingers closing along x_O.
Pose TopDown(const Eigen::Vector3d& p_OG) {
  Eigen::Matrix3d R;
  R.col(0) = Eigen::Vector3d::UnitX();
  R.col(2) = -Eigen::Vector3d::UnitZ();
  R.col(1) = R.col(2).cross(R.col(0));
  return MakePose(R, p_OG);
}

// A prism (z in [0, 0.04]) whose two sides facing -x and +x lean by `lean`
// radians from the y axis, so their normals make that angle with x.
TriangleMesh Trapezoid(double lean) {
  const double a = 0.02, b = 0.03, t = std::tan(lean);
  return testing::ExtrudePolygon(
      {{-a - b * t, -b}, {a + b * t, -b}, {a - b * t, b}, {-a + b * t, b}}, 0.0, 0.04);
}

TEST(GraspQuality, ParallelFacesAreAntipodal) {
  const TriangleMesh block =
      testing::BoxMesh(Eigen::Vector3d(0, 0, 0.02), Eigen::Vector3d(0.02, 0.03, 0.02));
  const ObjectRayCaster rays(block);
  GraspQualityOptions o;
  o.noise_samples = 0;
  std::mt19937 rng(1);
  const GraspQuality q =
      EvaluateGrasp(rays, {}, TopDown(Eigen::Vector3d(0, 0, 0.03)), 0.06, o, rng);
  ASSERT_TRUE(q.contacts.has_value());
  EXPECT_NEAR(q.contacts->width, 0.04, 1e-6);
  EXPECT_NEAR(q.contacts->a.travel, 0.01, 1e-6);
  EXPECT_EQ(q.contacts->a.patch, 9);  // a flat face touches the whole pad
  EXPECT_NEAR(q.contacts->a.n_O.x(), -1.0, 1e-9);
  EXPECT_TRUE(q.nominal.force_closure);
  EXPECT_NEAR(q.nominal.angle_a, 0.0, 1e-6);
  EXPECT_NEAR(q.score, 1.0, 1e-6);
  // Under pose noise the score drops but stays high on parallel faces.
  o.noise_samples = 32;
  const GraspQuality noisy =
      EvaluateGrasp(rays, {}, TopDown(Eigen::Vector3d(0, 0, 0.03)), 0.06, o, rng);
  EXPECT_LT(noisy.score, 1.0);
  EXPECT_GT(noisy.score, 0.7);
}

TEST(GraspQuality, FrictionConeDecidesOnLeaningFaces) {
  const double lean = 30.0 * M_PI / 180.0;
  const ObjectRayCaster rays(Trapezoid(lean));
  GraspQualityOptions o;
  o.noise_samples = 0;
  std::mt19937 rng(1);
  const Pose X = TopDown(Eigen::Vector3d(0, 0, 0.03));
  o.friction = 0.5;  // cone 26.6 deg < 30 deg
  const GraspQuality q = EvaluateGrasp(rays, {}, X, 0.1, o, rng);
  ASSERT_TRUE(q.contacts.has_value());
  EXPECT_NEAR(q.nominal.angle_a, lean, 1e-6);
  EXPECT_NEAR(q.nominal.angle_b, lean, 1e-6);
  EXPECT_FALSE(q.nominal.force_closure);
  EXPECT_EQ(q.score, 0.0);
  o.friction = 0.7;  // cone 35 deg > 30 deg
  const GraspQuality r = EvaluateGrasp(rays, {}, X, 0.1, o, rng);
  EXPECT_TRUE(r.nominal.force_closure);
  EXPECT_NEAR(r.score, 1.0 - lean / std::atan(0.7), 1e-6);
}

TEST(GraspQuality, ClosingOnNothingHasNoContacts) {
  const TriangleMesh block =
      testing::BoxMesh(Eigen::Vector3d(0, 0, 0.02), Eigen::Vector3d(0.02, 0.03, 0.02));
  const ObjectRayCaster rays(block);
  std::mt19937 rng(1);
  // Beside the block: both pads close on air.
  const GraspQuality q =
      EvaluateGrasp(rays, {}, TopDown(Eigen::Vector3d(0.1, 0, 0.03)), 0.06, {}, rng);
  EXPECT_FALSE(q.contacts.has_value());
  EXPECT_EQ(q.score, 0.0);
  GraspQualityOptions bad;
  bad.friction = -1.0;
  EXPECT_THROW(EvaluateGrasp(rays, {}, TopDown(Eigen::Vector3d(0, 0, 0.03)), 0.06, bad, rng),
               ArgumentError);
}

}  // namespace
}  // namespace kg
