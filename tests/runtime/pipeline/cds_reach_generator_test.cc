// The CDS reach generator on a kinematic tool: from starts around the
// approach side it ends at the grasp centre, aligned with the grasp, comes
// in along the approach axis, and never exceeds its speed cap.

#include "runtime/pipeline/cds_reach_generator.h"

#include <gtest/gtest.h>

#include <memory>
#include <random>

#include "learn/cds/cds_learner.h"
#include "learn/cds/reach_demo_generator.h"
#include "runtime/common/error.h"
#include "runtime/pipeline/object_model.h"

namespace kg {
namespace {

ObjectModel ModelWithLearnedCds() {
  std::mt19937 rng(7);
  ObjectModel m;
  m.cds = std::make_shared<const CdsModel>(
      LearnCds(GenerateReachDemos(ReachDemoOptions{}, rng).demos, CdsOptions{}).model);
  return m;
}

TEST(CdsReachGeneratorTest, ReachesTheGraspAlongTheApproachAxisWithinTheSpeedCap) {
  const ObjectModel object = ModelWithLearnedCds();
  CdsReachOptions options;
  options.max_speed = 0.2;
  CdsReachGenerator reach(options);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> lateral(-0.3, 0.3), depth(-0.5, -0.2), angle(-0.6, 0.6);
  const double dt = 0.001;
  for (int trial = 0; trial < 50; ++trial) {
    Pose X_GT = MakePose(
        Eigen::AngleAxisd(angle(rng), Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix(),
        Eigen::Vector3d(lateral(rng), lateral(rng), depth(rng)));
    reach.Start(object, X_GT, 0.05);
    double max_speed = 0.0, max_lateral_near = 0.0;
    int steps = 0;
    for (; steps < 30000 && X_GT.translation().norm() > 0.002; ++steps) {
      const Pose next = reach.Next(X_GT, dt);
      max_speed = std::max(max_speed, (next.translation() - X_GT.translation()).norm() / dt);
      X_GT = next;
      if (X_GT.translation().norm() < 0.03) {
        max_lateral_near = std::max(max_lateral_near, X_GT.translation().head<2>().norm());
      }
    }
    EXPECT_LE(X_GT.translation().norm(), 0.002) << "trial " << trial << " did not converge in 30 s";
    EXPECT_LE(max_speed, options.max_speed * (1 + 1e-9)) << trial;
    EXPECT_LT(max_lateral_near, 0.01)
        << "trial " << trial << ": off the approach axis near the grasp";
    EXPECT_LT(Eigen::AngleAxisd(X_GT.linear()).angle(), 1e-6)
        << "trial " << trial << ": not aligned";
  }
}

TEST(CdsReachGeneratorTest, RejectsBadOptionsAndNextBeforeStart) {
  CdsReachOptions bad;
  bad.max_speed = 0.0;
  EXPECT_THROW(CdsReachGenerator{bad}, ArgumentError);
  CdsReachGenerator reach;
  EXPECT_THROW(reach.Next(Pose::Identity(), 0.001), ArgumentError);
}

TEST(MakeReachGeneratorTest, KnowsCdsAndLine) {
  EXPECT_STREQ(MakeReachGenerator("cds")->name(), "cds");
  EXPECT_STREQ(MakeReachGenerator("line")->name(), "line");
  EXPECT_THROW(MakeReachGenerator("spline"), ArgumentError);
}

}  // namespace
}  // namespace kg
