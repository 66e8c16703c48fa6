#include "runtime/ppf/point_to_plane_icp.h"

#include <gtest/gtest.h>

#include <random>

#include "learn/ppf/ppf_model_builder.h"
#include "runtime/common/error.h"
#include "tests/testing/ppf_test_shapes.h"

namespace kg {
namespace {

TEST(PointToPlaneIcp, ConvergesFromAPerturbedPose) {
  const TriangleMesh mesh = testing::MakeIrregularPrism();
  PpfBuildOptions o;
  o.sampling_step_rel = 0.08;
  const PpfModel model = BuildPpfModel(mesh, Symmetry::kNone, "prism", o).model;
  const Pose X_SO =
      MakePose(AxisAngle(Eigen::Vector3d(1, -1, 2), 0.7), Eigen::Vector3d(0.05, 0.0, 0.6));
  const Surflets s = testing::VisibleSurflets(mesh, X_SO.inverse().translation(), X_SO, 3000, 5);
  const Eigen::Matrix3Xf p = s.points.cast<float>(), n = s.normals.cast<float>();
  std::mt19937 rng(9);
  std::normal_distribution<double> g(0.0, 1.0);
  IcpOptions icp;
  icp.max_iterations = 30;
  icp.initial_distance = 0.02;
  icp.final_distance = 0.004;
  for (int trial = 0; trial < 5; ++trial) {
    const Pose delta = MakePose(AxisAngle(Eigen::Vector3d(g(rng), g(rng), g(rng)), 0.06),
                                Eigen::Vector3d(g(rng), g(rng), g(rng)) * 0.003);
    const IcpResult r = RefinePose(model, p, n, X_SO * delta, icp);
    ASSERT_FALSE(r.failed);
    EXPECT_LT(RotationAngle(r.X_SO.linear(), X_SO.linear()), 0.003) << trial;
    EXPECT_LT((r.X_SO.translation() - X_SO.translation()).norm(), 3e-4) << trial;
    EXPECT_LT(r.rmse, 1e-3);
  }
  // Far away: too few correspondences, the initial pose comes back.
  const Pose far = Translation(Eigen::Vector3d(1, 1, 1)) * X_SO;
  const IcpResult r = RefinePose(model, p, n, far, icp);
  EXPECT_TRUE(r.failed);
  EXPECT_TRUE(r.X_SO.isApprox(far));
  icp.final_distance = 1.0;
  EXPECT_THROW(RefinePose(model, p, n, X_SO, icp), ArgumentError);
}

// Depth noise of 4 mm along the rays against a final gate of 3 mm: with
// the gate following the residuals (3 x their RMS) and with the schedule
// alone, the pose stays within 1 mm of the truth; a negative factor is
// refused.
TEST(PointToPlaneIcp, GateFollowsTheNoise) {
  const TriangleMesh mesh = testing::MakeIrregularPrism();
  PpfBuildOptions o;
  o.sampling_step_rel = 0.08;
  const PpfModel model = BuildPpfModel(mesh, Symmetry::kNone, "prism", o).model;
  const Pose X_SO =
      MakePose(AxisAngle(Eigen::Vector3d(1, -1, 2), 0.7), Eigen::Vector3d(0.05, 0.0, 0.6));
  const Surflets s = testing::VisibleSurflets(mesh, X_SO.inverse().translation(), X_SO, 3000, 5);
  Eigen::Matrix3Xf p = s.points.cast<float>();
  const Eigen::Matrix3Xf n = s.normals.cast<float>();
  std::mt19937 rng(3);
  std::normal_distribution<float> g(0.0f, 0.004f);
  for (Eigen::Index i = 0; i < p.cols(); ++i) p.col(i) += g(rng) * p.col(i).normalized();
  IcpOptions icp;
  icp.max_iterations = 12;
  icp.initial_distance = 0.02;
  icp.final_distance = 0.003;
  const IcpResult followed = RefinePose(model, p, n, X_SO, icp);
  icp.noise_gate_sigmas = 0;
  const IcpResult scheduled = RefinePose(model, p, n, X_SO, icp);
  ASSERT_FALSE(followed.failed);
  ASSERT_FALSE(scheduled.failed);
  const double e_followed = (followed.X_SO.translation() - X_SO.translation()).norm();
  EXPECT_LT(e_followed, 1e-3);
  EXPECT_LT((scheduled.X_SO.translation() - X_SO.translation()).norm(), 1e-3);
  icp.noise_gate_sigmas = -1;
  EXPECT_THROW(RefinePose(model, p, n, X_SO, icp), ArgumentError);
}

}  // namespace
}  // namespace kg
