// Every shipped object has at least 10 grasps of its grasp set that lift it
// in the simulated world, executed as `kgrasp sim grasp` does (object 0.65 m
// ahead of the arm base, yaw 0, fresh world per grasp, the LiftRule's lift:
// 10 cm, or more where the object can swing down about the fingers). The grasp
// set is built as the bundle compiler builds it (grasp database with the
// compiler's seed, then the yaw-robustness filter for objects symmetric
// about z). Grasps are tried best first until 10 have lifted; every lift
// must also be reported by the gripper as holding.
//
// The plate, pinched at its 3-6 mm rim, turns about the fingers (the pads
// cannot hold the moment of its 13 cm overhang) and comes up hanging from
// the pinch, clear of the table only because the LiftRule lifts it by its
// 26 cm swing: at 10 cm its far edge would still be on the table.

#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <string>

#include "grasp_db/database/grasp_database.h"
#include "learn/bundle_compiler/yaw_robust_grasps.h"
#include "models/kitchenware.h"
#include "runtime/arm/kuka_lwr4.h"
#include "sim/physics/grasp_trial.h"

namespace kg {
namespace {

constexpr int kRequired = 10;

class ShippedGraspsTest : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedGraspsTest, AtLeastTenGraspsLift) {
  const KitchenObject object = MakeKitchenObject(GetParam());
  const GraspDatabaseOptions db_options;
  GraspSet set = BuildGraspDatabase(object.mesh, object.name, db_options).grasps;
  if (object.symmetry == Symmetry::kContinuousZ) {
    set = KeepYawRobustGrasps(set, object.mesh, db_options.gripper).grasps;
  }
  ASSERT_GE(set.size(), static_cast<size_t>(kRequired));

  Scene scene;
  SceneObject o;
  o.name = object.name;
  o.X_WO = Translation(Eigen::Vector3d(0.65, 0.0, scene.table.height));
  o.geometry = object.collision();
  scene.objects.push_back(o);
  const SimWorldOptions world_options;
  const ArmModel arm = KukaLwr4(world_options.gripper.X_GF().inverse());
  const GraspTrialOptions trial;
  std::mt19937 rng(1);
  int lifted = 0, tried = 0, holding = 0;
  for (size_t k = 0; k < set.size() && lifted < kRequired; ++k, ++tried) {
    SimWorld world(scene, arm, world_options);
    const GraspTrialResult r = RunGraspTrial(world, 0, set[k], trial, rng);
    EXPECT_EQ(world.warnings().total(), 0) << "grasp " << k;
    if (r.lifted()) {
      ++lifted;
      holding += r.holding;
    }
  }
  EXPECT_GE(lifted, kRequired) << object.name << ": " << lifted << " of " << tried
                               << " grasps lifted";
  EXPECT_EQ(holding, lifted) << object.name << ": the gripper reported holding on " << holding
                             << " of the " << lifted << " lifts";
  RecordProperty("tried", tried);
  RecordProperty("holding", holding);
  std::printf("%s: %d of %d grasps tried lifted, %d of them with holding()\n", object.name.c_str(),
              lifted, tried, holding);
}

INSTANTIATE_TEST_SUITE_P(Shipped, ShippedGraspsTest,
                         ::testing::Values("mug", "wine_glass", "soda_can", "tapered_cup", "bowl",
                                           "plate"),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

}  // namespace
}  // namespace kg
