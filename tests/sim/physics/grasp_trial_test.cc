#include "sim/physics/grasp_trial.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "models/kitchenware.h"
#include "runtime/arm/kuka_lwr4.h"
#include "runtime/common/error.h"

namespace kg {
namespace {

constexpr double kLift = 0.10;

Scene CupScene(const Eigen::Vector3d& p_W) {
  Scene scene;
  scene.X_WB = Translation(Eigen::Vector3d(0.0, 0.0, 0.75));
  SceneObject cup;
  cup.name = "tapered_cup";
  cup.X_WO = Translation(p_W);
  cup.geometry = MakeKitchenObject("tapered_cup").collision();
  scene.objects.push_back(cup);
  return scene;
}

// A side grasp of the tapered cup (72 mm across at 70 mm up): approach along
// +x_O towards the axis, fingers closing along y_O, palm behind.
Grasp SideGrasp(double offset_y) {
  Grasp g;
  Eigen::Matrix3d R;
  R.col(0) = Eigen::Vector3d::UnitY();  // closing
  R.col(1) = Eigen::Vector3d::UnitZ();
  R.col(2) = Eigen::Vector3d::UnitX();  // approach
  g.X_OG = MakePose(R, Eigen::Vector3d(0.0, offset_y, 0.07));
  g.standoff = 0.1;
  g.opening = 0.1;
  g.width = 0.072;
  return g;
}

GraspTrialResult RunTrial(const Scene& scene, const Grasp& grasp) {
  const SimWorldOptions opt;
  SimWorld world(scene, KukaLwr4(opt.gripper.X_GF().inverse()), opt);
  GraspTrialOptions trial;
  trial.lift.min_height = kLift;
  std::mt19937 rng(17);
  const GraspTrialResult r = RunGraspTrial(world, 0, grasp, trial, rng);
  EXPECT_EQ(world.warnings().total(), 0);
  return r;
}

TEST(GraspTrialTest, GoodGraspLiftsTheCup) {
  const GraspTrialResult r = RunTrial(CupScene({0.7, 0.0, 0.75}), SideGrasp(0.0));
  EXPECT_EQ(r.outcome, GraspOutcome::kLifted) << r.reason;
  EXPECT_GE(r.object_rise, 0.09) << r.reason;
  EXPECT_GE(r.origin_rise, 0.09) << r.reason;
  EXPECT_LT(r.pinch_slip, 0.005) << r.reason;  // the cup stayed in the pinch
  EXPECT_LT(r.tilt, 0.05);
  EXPECT_EQ(r.lift_height,
            kLift);  // a side grasp 70 mm up the 100 mm cup: no swing below the table
  EXPECT_NEAR(r.gripper_rise, kLift, 0.005);
  EXPECT_TRUE(r.holding);
  EXPECT_FALSE(r.object_on_table);
  EXPECT_GT(r.finger_contacts, 0);
  EXPECT_NEAR(r.width_final, 0.072, 0.004);
  EXPECT_FALSE(r.table_contact);
  EXPECT_LT(r.object_shift, 0.005);
}

TEST(GraspTrialTest, BadGraspMissesAndDoesNotLift) {
  // The grasp centre 60 mm beside the axis: both fingers pass the cup by.
  const GraspTrialResult r = RunTrial(CupScene({0.7, 0.0, 0.75}), SideGrasp(0.06));
  EXPECT_EQ(r.outcome, GraspOutcome::kNotLifted) << r.reason;
  EXPECT_LT(r.object_rise, 0.01) << r.reason;
  EXPECT_LT(r.origin_rise, 0.01) << r.reason;
  EXPECT_GT(r.pinch_slip, 0.09) << r.reason;  // the gripper left it behind
  EXPECT_NEAR(r.gripper_rise, kLift, 0.005);
  EXPECT_LT(r.width_final, 0.001);
  EXPECT_FALSE(r.holding);
}

// A pinch of the tapered cup's 2.5 mm wall from above (fingers 10 mm inside
// and outside the rim, closing radially): the wall is much thinner than the
// travel at which the fingers' position gains would reach the force limit,
// yet the gripper reports holding (the fingers stopped by the wall press at
// the force limit) and the cup comes up.
TEST(GraspTrialTest, ThinWallPinchHoldsAtTheForceLimit) {
  const double rim_r = 0.040, wall = 0.0025, height = 0.100;
  Grasp g;
  Eigen::Matrix3d R;
  R.col(0) = Eigen::Vector3d::UnitX();   // closing: radial
  R.col(2) = -Eigen::Vector3d::UnitZ();  // approach: straight down
  R.col(1) = R.col(2).cross(R.col(0));
  g.X_OG = MakePose(R, Eigen::Vector3d(rim_r - 0.5 * wall, 0.0, height - 0.008));
  g.standoff = 0.1;
  g.opening = 0.025;
  g.width = wall;
  const GraspTrialResult r = RunTrial(CupScene({0.6, 0.0, 0.75}), g);
  EXPECT_EQ(r.outcome, GraspOutcome::kLifted) << r.reason;
  EXPECT_TRUE(r.holding) << r.reason;
  EXPECT_LT(r.width_final, 2.0 * wall);
  EXPECT_GT(r.width_final, 0.001);
  EXPECT_FALSE(r.object_on_table);
}

TEST(GraspTrialTest, OutOfReachIsUnreachable) {
  const GraspTrialResult r = RunTrial(CupScene({1.4, 0.0, 0.75}), SideGrasp(0.0));
  EXPECT_EQ(r.outcome, GraspOutcome::kUnreachable);
  EXPECT_NE(r.reason.find("pre-grasp"), std::string::npos) << r.reason;
}

// The side grasp from the cup's far side (approach along -x_O, towards the
// arm): out of reach as stored. The cup declared symmetric about z, the trial
// turns it about the axis until the arm reaches it, and the cup comes up.
TEST(GraspTrialTest, ASymmetricObjectsGraspIsTurnedToAReachableYaw) {
  Grasp far = SideGrasp(0.0);
  far.X_OG =
      MakePose(AxisAngle(Eigen::Vector3d::UnitZ(), M_PI), Eigen::Vector3d::Zero()) * far.X_OG;
  Scene scene = CupScene({0.7, 0.0, 0.75});
  const GraspTrialResult stored = RunTrial(scene, far);
  EXPECT_EQ(stored.outcome, GraspOutcome::kUnreachable) << stored.reason;
  EXPECT_EQ(stored.yaw, 0.0);
  scene.objects[0].symmetry = Symmetry::kContinuousZ;
  const GraspTrialResult turned = RunTrial(scene, far);
  EXPECT_EQ(turned.outcome, GraspOutcome::kLifted) << turned.reason;
  EXPECT_GT(std::abs(turned.yaw), 0.5 * M_PI) << turned.yaw;
  // A grasp reachable as stored keeps its yaw.
  EXPECT_EQ(RunTrial(scene, SideGrasp(0.0)).yaw, 0.0);
}

// A grasp set of `grasps` (scores best first), each from one placeholder box.
GraspSet SetOf(std::vector<Grasp> grasps) {
  for (size_t i = 0; i < grasps.size(); ++i) {
    grasps[i].score = 0.9 - 0.1 * static_cast<double>(i);
    grasps[i].box = 0;
    grasps[i].face = 0;
  }
  return GraspSet(grasps, {OrientedBox()}, GraspSetInfo());
}

TEST(GraspTrialTest, GraspTrialsRunEachGraspOfTheRangeInAFreshWorld) {
  const GraspSet set = SetOf({SideGrasp(0.0), SideGrasp(0.06)});
  const SimWorldOptions world;
  GraspTrialOptions trial;
  trial.lift.min_height = kLift;
  std::mt19937 rng(17);
  std::vector<int> done;
  const GraspTrials trials = RunGraspTrials(
      CupScene({0.7, 0.0, 0.75}), 0, set, 0, 1, world, trial, rng,
      [&](const GraspTrials& so_far) { done.push_back(static_cast<int>(so_far.results.size())); });
  EXPECT_EQ(done, (std::vector<int>{1, 2}));
  EXPECT_EQ(trials.first, 0);
  EXPECT_EQ(trials.last, 1);
  ASSERT_EQ(trials.results.size(), 2u);
  // Each grasp's outcome is the one it has alone (the two tests above).
  EXPECT_EQ(trials.results[0].outcome, GraspOutcome::kLifted) << trials.results[0].reason;
  EXPECT_EQ(trials.results[1].outcome, GraspOutcome::kNotLifted) << trials.results[1].reason;
  EXPECT_EQ(trials.count(GraspOutcome::kLifted), 1);
  EXPECT_EQ(trials.count(GraspOutcome::kNotLifted), 1);
  EXPECT_EQ(trials.count(GraspOutcome::kUnreachable), 0);
}

TEST(GraspTrialTest, GraspTrialsRejectARangeOutsideTheSet) {
  const GraspSet set = SetOf({SideGrasp(0.0)});
  std::mt19937 rng(17);
  const Scene scene = CupScene({0.7, 0.0, 0.75});
  EXPECT_THROW(RunGraspTrials(scene, 0, set, 0, 1, SimWorldOptions(), GraspTrialOptions(), rng),
               ArgumentError);
  EXPECT_THROW(RunGraspTrials(scene, 0, set, 1, 0, SimWorldOptions(), GraspTrialOptions(), rng),
               ArgumentError);
  EXPECT_THROW(RunGraspTrials(scene, 0, set, -1, 0, SimWorldOptions(), GraspTrialOptions(), rng),
               ArgumentError);
}

}  // namespace
}  // namespace kg
