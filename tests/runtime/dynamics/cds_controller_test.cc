// The CDS model file layout and the controller (Algorithm 1) on a hand-made
// model whose parts are known: a linear master (rate 1/s), a linear slave
// (rate 1.5/s) and an inference mixture of two lines through the origin,
// steep near the grasp (xi_A = -10 |xi_T|) and shallower further out (-2 |xi_T|).

#include "runtime/dynamics/cds_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "runtime/bundle/bundle_sections.h"
#include "runtime/bundle/h5.h"
#include "runtime/common/error.h"
#include "tests/testing/allocation_counter.h"

namespace kg {
namespace {

SedsModel LinearSeds(int dim, double rate) {
  SedsModel m;
  m.gating.priors = Eigen::VectorXd::Ones(1);
  m.gating.means = Eigen::MatrixXd::Zero(dim, 1);
  m.gating.covariances = {Eigen::MatrixXd::Identity(dim, dim) * 0.01};
  m.A = {-rate * Eigen::MatrixXd::Identity(dim, dim)};
  m.target = Eigen::VectorXd::Zero(dim);
  m.margin = 0.1;
  m.data_min = Eigen::VectorXd::Constant(dim, -0.3);
  m.data_max = Eigen::VectorXd::Constant(dim, 0.3);
  m.demo_starts = Eigen::MatrixXd::Constant(dim, 1, -0.3);
  return m;
}

CdsModel HandMadeModel() {
  CdsModel m;
  m.master = LinearSeds(2, 1.0);
  m.slave = LinearSeds(1, 1.5);
  m.inference.priors = Eigen::Vector2d(0.3, 0.7);
  m.inference.means = Eigen::MatrixXd(2, 2);
  m.inference.means << 0.005, 0.15, -0.05, -0.3;
  Eigen::Matrix2d near, far;
  near << 1e-4, -1e-3, -1e-3, 1e-2 + 1e-6;
  far << 0.01, -0.02, -0.02, 0.04 + 1e-4;
  m.inference.covariances = {near, far};
  return m;
}

TEST(CdsModelTest, WriteReadRoundTrip) {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / "kg_cds_model_roundtrip.h5";
  const CdsModel m = HandMadeModel();
  {
    h5::File f = h5::File::Create(file.string());
    h5::Group g = f.Root().CreateGroup(kCdsSection);
    WriteCdsModel(g, m);
  }
  h5::File f = h5::File::OpenReadOnly(file.string());
  const CdsModel r = ReadCdsModel(f.Root().OpenGroup(kCdsSection));
  EXPECT_EQ(r.master.dim(), 2);
  EXPECT_EQ(r.slave.dim(), 1);
  EXPECT_DOUBLE_EQ(r.inference.covariances[1](1, 0), -0.02);
  EXPECT_DOUBLE_EQ(r.alpha, 1.0);
  EXPECT_NEAR(ConditionalApproach(r.inference, 0.0), 0.0, 1e-15);
  EXPECT_NEAR(ConditionalApproach(r.inference, 0.3), -0.6, 1e-6);
  std::filesystem::remove(file);
}

TEST(CdsModelTest, RejectsWrongDimensions) {
  CdsModel m = HandMadeModel();
  m.master = LinearSeds(3, 1.0);
  std::string error;
  EXPECT_FALSE(IsValid(m, &error));
  EXPECT_NE(error.find("master"), std::string::npos);
  EXPECT_THROW(CdsController{m}, ArgumentError);
}

TEST(CdsControllerTest, StepFollowsAlgorithmOne) {
  CdsControllerOptions o;
  o.dt = 0.01;
  const CdsController c(HandMadeModel(), o);
  const Eigen::Vector3d p(0.3, 0.4, -0.1);
  const CdsCommand cmd = c.Step(c.Begin(p, Eigen::Quaterniond::Identity()), p);
  // Master: xidot_T = -xi_T; xi_T' = 0.99 xi_T, |xi_T'| = 0.495.
  EXPECT_NEAR(cmd.v_GE.x(), -0.3, 1e-12);
  EXPECT_NEAR(cmd.v_GE.y(), -0.4, 1e-12);
  // Slave: xi_A~ = -2 * 0.495 = -0.99 (the far line); xidot_A = -1.5 (-0.1 + 0.99).
  EXPECT_NEAR(c.CoupledApproach(0.495), -0.99, 1e-9);
  EXPECT_NEAR(cmd.v_GE.z(), -1.5 * 0.89, 1e-8);
}

TEST(CdsControllerTest, StepDoesNotAllocate) {
  const CdsController c(HandMadeModel());
  const Eigen::Vector3d p(0.1, -0.2, -0.3);
  const CdsReach reach = c.Begin(p, Eigen::Quaterniond::Identity());
  const std::size_t before = testing::ThreadAllocations();
  double sum = 0;
  for (int i = 0; i < 100; ++i) sum += c.Step(reach, p * (1.0 - 0.001 * i)).v_GE.sum();
  EXPECT_EQ(testing::ThreadAllocations() - before, 0u);
  EXPECT_TRUE(std::isfinite(sum));
}

TEST(CdsControllerTest, ConvergesAlongTheApproachAxisAndAlignsOrientation) {
  const CdsController c(HandMadeModel());
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  const Eigen::Quaterniond q0(Eigen::AngleAxisd(2.0, Eigen::Vector3d(1, 1, 0).normalized()));
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector3d p0(u(rng), u(rng), std::min(u(rng), 0.0));
    const CdsRollout r = RolloutCds(c, p0, q0, {});
    ASSERT_TRUE(r.converged) << p0.transpose();
    EXPECT_LT(r.final_distance, 1e-3);
    EXPECT_LT(r.max_approach_angle_deg, 5.0) << p0.transpose();
    // Orientation: the gripper z axis is along z_G within the last 5 cm.
    for (int j = 0; j < r.positions.cols(); ++j) {
      if (r.positions.col(j).norm() > 0.05) continue;
      const Eigen::Quaterniond q(r.orientations(0, j), r.orientations(1, j), r.orientations(2, j),
                                 r.orientations(3, j));
      EXPECT_LT(q.angularDistance(Eigen::Quaterniond::Identity()), 1e-9);
    }
  }
}

TEST(CdsControllerTest, AnswersAPushWithoutReplanning) {
  const CdsController c(HandMadeModel());
  CdsRolloutOptions o;
  o.pushes = {{1.0, Eigen::Vector3d(0.06, -0.05, 0.03)}};
  const CdsRollout r =
      RolloutCds(c, Eigen::Vector3d(0.2, 0.1, -0.25), Eigen::Quaterniond::Identity(), o);
  EXPECT_TRUE(r.converged);
  EXPECT_LT(r.max_approach_angle_deg, 5.0);
}

}  // namespace
}  // namespace kg
