// CDS learned from generated reach demos: stability of the parts, the
// inference constraint, and closed-loop rollouts from random starts.

#include "learn/cds/cds_learner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "learn/cds/reach_demo_generator.h"
#include "runtime/dynamics/cds_controller.h"
#include "runtime/dynamics/stability_verification.h"

namespace kg {
namespace {

const CdsResult& Learned() {
  static const CdsResult result = [] {
    std::mt19937 rng(7);
    return LearnCds(GenerateReachDemos(ReachDemoOptions{}, rng).demos, CdsOptions{});
  }();
  return result;
}

// Random starts in the 0.6 m box around the grasp point, leaving out the
// half behind the object (z > 0) and the 5 cm ball around the grasp.
std::vector<Eigen::Vector3d> Starts(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  std::vector<Eigen::Vector3d> starts;
  while (static_cast<int>(starts.size()) < n) {
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    if (p.z() <= 0 && p.norm() > 0.05) starts.push_back(p);
  }
  return starts;
}

TEST(CdsLearnerTest, GeneratorMakesDemosEndingAlongTheApproachAxis) {
  std::mt19937 rng(1);
  const DemoSet set = GenerateReachDemos(ReachDemoOptions{}, rng);
  ASSERT_EQ(set.demos.size(), 8u);
  for (const Demo& d : set.demos) {
    EXPECT_LT(d.x(2, 0), -0.2);
    EXPECT_EQ(d.x.col(d.x.cols() - 1).norm(), 0.0);
    // The last 5 cm: on the approach axis up to the noise (sd 0.5 mm per axis at 5 cm).
    for (int i = 0; i < d.x.cols(); ++i) {
      if (d.x.col(i).norm() < 0.05) EXPECT_LT(d.x.col(i).head<2>().norm(), 2.5e-3);
    }
  }
}

TEST(CdsLearnerTest, MasterAndSlavePassVerification) {
  VerificationOptions o;
  o.grid_points = 5000;
  o.random_points = 5000;
  const CdsVerificationReport r = VerifyCds(Learned().model, o);
  EXPECT_TRUE(r.passed()) << r.Text();
}

TEST(CdsLearnerTest, InferenceConstraintHolds) {
  EXPECT_LT(std::abs(ConditionalApproach(Learned().model.inference, 0.0)), 1e-6);
  EXPECT_LT(Learned().summary.constraint_residual, 1e-6);
}

TEST(CdsLearnerTest, ConvergesAlongTheApproachAxisFromRandomStarts) {
  const CdsController c(Learned().model);
  int i = 0;
  for (const Eigen::Vector3d& p0 : Starts(1000, 11)) {
    CdsRolloutOptions o;
    if (i++ % 2) o.pushes = {{0.5, Eigen::Vector3d(0.05, -0.05, 0.03)}};
    const CdsRollout r = RolloutCds(c, p0, Eigen::Quaterniond::Identity(), o);
    ASSERT_TRUE(r.converged) << p0.transpose();
    EXPECT_LT(r.final_distance, 1e-3);
    EXPECT_LT(r.max_approach_angle_deg, 5.0) << p0.transpose();
  }
}

}  // namespace
}  // namespace kg
