#include "sim/physics/sim_world.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <random>

#include "models/kitchenware.h"
#include "runtime/arm/kuka_lwr4.h"
#include "runtime/common/error.h"
#include "sim/physics/world_mjcf.h"

namespace kg {
namespace {

Scene CupScene() {
  Scene scene;
  scene.X_WB = Translation(Eigen::Vector3d(0.0, 0.0, 0.75));
  SceneObject cup;
  cup.name = "tapered_cup";
  cup.X_WO = MakePose(AxisAngle(Eigen::Vector3d::UnitZ(), 0.4), Eigen::Vector3d(0.7, 0.1, 0.75));
  cup.geometry = MakeKitchenObject("tapered_cup").collision();
  scene.objects.push_back(cup);
  return scene;
}

ArmModel Lwr(const SimWorldOptions& opt = {}) { return KukaLwr4(opt.gripper.X_GF().inverse()); }

// The MJCF arm and the KDL chain agree: the gripper body sits at X_WB * X_BF(q).
TEST(SimWorldTest, MjcfArmMatchesKinematics) {
  SimWorld world(CupScene(), Lwr());
  const int body = mj_name2id(world.model(), mjOBJ_BODY, kGripperBodyName);
  ASSERT_GE(body, 0);
  std::mt19937 rng(3);
  const JointLimits& lim = world.arm().limits();
  for (int t = 0; t < 20; ++t) {
    JointVector q;
    for (int i = 0; i < kArmDof; ++i)
      q[i] = std::uniform_real_distribution<double>(lim.lower[i], lim.upper[i])(rng);
    world.arm().Reset(q);
    world.Forward();
    const double* p = world.data()->xpos + 3 * body;
    const double* qu = world.data()->xquat + 4 * body;
    const Pose X_WF = MakePose(Eigen::Quaterniond(qu[0], qu[1], qu[2], qu[3]).toRotationMatrix(),
                               Eigen::Vector3d(p[0], p[1], p[2]));
    const Pose expected = world.arm().base_pose() * world.arm().kinematics().FlangePose(q);
    EXPECT_LT((X_WF.translation() - expected.translation()).norm(), 1e-9);
    EXPECT_LT(RotationAngle(X_WF.linear(), expected.linear()), 1e-9);
  }
}

// Each finger is finger_cells_along x finger_cells_across boxes that tile
// the gripper model's finger box: same volume, same bounds, same mass.
TEST(SimWorldTest, FingerCellsTileTheFingerBox) {
  SimWorldOptions opt;
  opt.finger_cells_along = 3;
  opt.finger_cells_across = 2;
  SimWorld world(CupScene(), Lwr(opt), opt);
  const mjModel* m = world.model();
  for (const Finger f : {Finger::kA, Finger::kB}) {
    const int body = mj_name2id(m, mjOBJ_BODY, FingerBodyName(f).c_str());
    ASSERT_GE(body, 0);
    const OrientedBox finger = opt.gripper.FingerBox(f, opt.gripper.max_opening);
    int cells = 0;
    double volume = 0.0;
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_bodyid[g] != body) continue;
      ++cells;
      const Eigen::Vector3d half(m->geom_size[3 * g], m->geom_size[3 * g + 1],
                                 m->geom_size[3 * g + 2]);
      volume += 8.0 * half.prod();
      // Cell centres in the finger body frame are offsets along the finger box's axes.
      const Eigen::Vector3d c(m->geom_pos[3 * g], m->geom_pos[3 * g + 1], m->geom_pos[3 * g + 2]);
      lo = lo.cwiseMin(c - half);
      hi = hi.cwiseMax(c + half);
      EXPECT_EQ(m->geom_condim[g], 4);
    }
    EXPECT_EQ(cells, 6);
    EXPECT_NEAR(volume, finger.volume(), 1e-12) << "the cells overlap or leave gaps";
    EXPECT_LT(((hi - lo) - 2.0 * finger.half_extents).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_NEAR(m->body_mass[body], opt.finger_mass, 1e-9);
  }
}

// With gravity compensation the servo holds a commanded pose: no sag.
TEST(SimWorldTest, ArmHoldsConfigurationUnderGravity) {
  SimWorld world(CupScene(), Lwr());
  const JointVector q = world.arm().positions();
  world.StepFor(1.0);
  EXPECT_LT((world.arm().positions() - q).cwiseAbs().maxCoeff(), 1e-4);
  JointVector target = q;
  target[1] += 0.2;
  target[3] -= 0.3;
  world.arm().CommandPositions(target);
  world.StepFor(1.5);
  EXPECT_LT((world.arm().positions() - target).cwiseAbs().maxCoeff(), 2e-3);
  EXPECT_EQ(world.warnings().total(), 0);
}

TEST(SimWorldTest, ObjectRestsOnTheTable) {
  const Scene scene = CupScene();
  SimWorld world(scene, Lwr());
  world.StepFor(1.0);
  const Pose X_WO = world.ObjectPose(0);
  EXPECT_LT((X_WO.translation() - scene.objects[0].X_WO.translation()).norm(), 1e-3);
  EXPECT_LT(RotationAngle(X_WO.linear(), scene.objects[0].X_WO.linear()), 0.01);
  EXPECT_LT(world.ObjectSpeed(0), 1e-3);
  EXPECT_EQ(world.RobotTableContacts(), 0);
  EXPECT_EQ(world.warnings().total(), 0);
}

TEST(SimWorldTest, SetObjectPoseTeleports) {
  SimWorld world(CupScene(), Lwr());
  const Pose X =
      MakePose(AxisAngle(Eigen::Vector3d::UnitZ(), -1.0), Eigen::Vector3d(0.6, -0.2, 0.75));
  world.SetObjectPose(0, X);
  EXPECT_LT((world.ObjectPose(0).matrix() - X.matrix()).norm(), 1e-9);
  EXPECT_THROW(world.ObjectPose(1), ArgumentError);
}

TEST(SimWorldTest, GripperMovesToWidthAndDoesNotHoldAir) {
  SimWorld world(CupScene(), Lwr());
  SimGripper& g = world.gripper();
  EXPECT_NEAR(g.width(), g.max_width(), 1e-9);
  g.Move(0.05, 20.0);
  world.StepFor(1.0);
  EXPECT_NEAR(g.width(), 0.05, 1e-3);
  EXPECT_FALSE(g.holding());
  g.Move(0.0, 20.0);
  world.StepFor(1.0);
  EXPECT_LT(g.width(), 1e-3);
  EXPECT_FALSE(g.holding());
  EXPECT_THROW(g.Move(0.2, 20.0), ArgumentError);
  EXPECT_THROW(g.Move(0.05, 500.0), ArgumentError);
}

TEST(SimWorldTest, RejectsBadInputs) {
  Scene scene = CupScene();
  scene.objects[0].geometry.convex_pieces.clear();
  EXPECT_THROW(SimWorld(scene, Lwr()), ArgumentError);
  SimWorldOptions opt;
  opt.timestep = 0.0;
  EXPECT_THROW(SimWorld(CupScene(), Lwr(), opt), ArgumentError);
  // A tool frame that is not the gripper's grasp centre.
  EXPECT_THROW(SimWorld(CupScene(), KukaLwr4(Pose::Identity())), ArgumentError);
}

}  // namespace
}  // namespace kg
