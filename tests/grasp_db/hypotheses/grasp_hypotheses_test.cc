// Hypotheses and their checks: ray inside test, FCL gripper checks, the
// one-fingertip shift rule in a constructed case, hypothesis generation.

#include <gtest/gtest.h>

#include "grasp_db/hypotheses/finger_closing.h"
#include "grasp_db/hypotheses/grasp_hypothesis.h"
#include "grasp_db/hypotheses/gripper_collision_checker.h"
#include "grasp_db/hypotheses/hypothesis_check.h"
#include "runtime/common/error.h"
#include "tests/testing/grasp_test_shapes.h"

namespace kg {
namespace {

// A 40 x 40 x 40 mm block standing on the origin.
TriangleMesh Block() {
  return testing::BoxMesh(Eigen::Vector3d(0, 0, 0.02), Eigen::Vector3d(0.02, 0.02, 0.02));
}

// Tool pose approaching straight down (-z_O) with the fingers closing along x_O.
Pose TopDown(const Eigen::Vector3d& p_OG) {
  Eigen::Matrix3d R;
  R.col(0) = Eigen::Vector3d::UnitX();
  R.col(2) = -Eigen::Vector3d::UnitZ();
  R.col(1) = R.col(2).cross(R.col(0));
  return MakePose(R, p_OG);
}

TEST(ObjectRayCaster, InsideTestCountsOverlappingPartsAsInside) {
  const TriangleMesh a =
      testing::BoxMesh(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.02, 0.02, 0.02));
  const TriangleMesh b =
      testing::BoxMesh(Eigen::Vector3d(0.03, 0, 0), Eigen::Vector3d(0.02, 0.01, 0.01));
  const ObjectRayCaster rays(Merge({a, b}));
  EXPECT_TRUE(rays.IsInside(Eigen::Vector3d(-0.01, 0.0, 0.0)));
  EXPECT_TRUE(
      rays.IsInside(Eigen::Vector3d(0.015, 0.0, 0.0)));  // in both parts: parity would say outside
  EXPECT_TRUE(rays.IsInside(Eigen::Vector3d(0.045, 0.0, 0.0)));
  EXPECT_FALSE(rays.IsInside(Eigen::Vector3d(0.045, 0.015, 0.0)));
  EXPECT_FALSE(rays.IsInside(Eigen::Vector3d(0.0, 0.0, 0.05)));
  const auto hit = rays.Cast(Eigen::Vector3d(-0.1, 0.0, 0.0), Eigen::Vector3d::UnitX(), 1.0);
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->t, 0.08, 1e-6);
  EXPECT_NEAR(hit->n_O.x(), -1.0, 1e-9);
  EXPECT_FALSE(
      rays.Cast(Eigen::Vector3d(-0.1, 0.0, 0.0), Eigen::Vector3d::UnitX(), 0.05).has_value());
}

TEST(GripperCollisionChecker, BoxesInsideTheObjectCollide) {
  const TriangleMesh block = Block();
  const ObjectRayCaster rays(block);
  const GripperCollisionChecker checker(block, rays, {});
  OrientedBox inside;
  inside.X_FB = Translation(Eigen::Vector3d(0, 0, 0.02));
  inside.half_extents = Eigen::Vector3d::Constant(0.005);
  EXPECT_TRUE(checker.Collides(inside));
  OrientedBox crossing = inside;
  crossing.X_FB = Translation(Eigen::Vector3d(0.02, 0, 0.02));
  EXPECT_TRUE(checker.Collides(crossing));
  OrientedBox outside = inside;
  outside.X_FB = Translation(Eigen::Vector3d(0.04, 0, 0.02));
  EXPECT_FALSE(checker.Collides(outside));
}

TEST(GripperCollisionChecker, SeesEachPartOfTheGripper) {
  const TriangleMesh block = Block();
  const ObjectRayCaster rays(block);
  const GripperCollisionChecker checker(block, rays, {});
  // Straddling the block from above with room to spare: free.
  EXPECT_FALSE(checker.Check(TopDown(Eigen::Vector3d(0, 0, 0.03)), 0.05, 0.06).any());
  // Too narrow: both fingers land in the block.
  const GripperCollision narrow = checker.Check(TopDown(Eigen::Vector3d(0, 0, 0.03)), 0.02, 0.06);
  EXPECT_TRUE(narrow.finger_a && narrow.finger_b);
  // Too deep: the palm reaches the top face.
  const GripperCollision deep = checker.Check(TopDown(Eigen::Vector3d(0, 0, -0.015)), 0.05, 0.0);
  EXPECT_TRUE(deep.palm);
}

TEST(HypothesisCheck, ShiftRuleTurnsAOneSidedCollisionIntoAKeptGrasp) {
  const TriangleMesh block = Block();
  const ObjectRayCaster rays(block);
  const GripperCollisionChecker checker(block, rays, {});
  // Centred 15 mm off the block's axis with a 60 mm opening: finger A's pad
  // (x = -15 mm) cuts into the block (x >= -20 mm), finger B (x = +45 mm) is free.
  GraspHypothesis h;
  h.X_OG = TopDown(Eigen::Vector3d(0.015, 0.0, 0.03));
  h.opening = 0.06;
  h.box = 0;
  h.face = 4;
  HypothesisCheckOptions o;
  const GripperCollision c = checker.Check(h.X_OG, h.opening, o.standoff);
  ASSERT_TRUE(c.finger_a);
  ASSERT_FALSE(c.finger_b || c.palm);

  o.shift_rule = false;
  EXPECT_EQ(CheckHypothesis(h, checker, rays, o).verdict, HypothesisVerdict::kOneFingerCollides);

  o.shift_rule = true;
  const HypothesisCheck r = CheckHypothesis(h, checker, rays, o);
  ASSERT_EQ(r.verdict, HypothesisVerdict::kKeptShifted);
  // Towards A's side (-x), by the first 2 mm step past the 5 mm needed.
  EXPECT_NEAR(r.shift, -0.006, 1e-9);
  EXPECT_NEAR(r.X_OG.translation().x(), 0.009, 1e-9);
  EXPECT_FALSE(checker.Check(r.X_OG, h.opening, o.standoff).any());
  const auto contacts = CloseGripper(rays, checker.gripper(), r.X_OG, h.opening);
  ASSERT_TRUE(contacts.has_value());
  EXPECT_NEAR(contacts->a.p_O.x(), -0.02, 1e-6);
  EXPECT_NEAR(contacts->b.p_O.x(), 0.02, 1e-6);
  EXPECT_NEAR(contacts->width, 0.04, 1e-6);
}

TEST(HypothesisCheck, ShiftRuleStopsAtTheFreeFingersGap) {
  // A 100 mm wide slab: with a 60 mm opening offset by 45 mm, B is clear of
  // the slab's edge by 10 mm but A is buried 40 mm deep; a 10 mm shift
  // cannot free A, so the hypothesis is dropped.
  const TriangleMesh slab =
      testing::BoxMesh(Eigen::Vector3d(0, 0, 0.02), Eigen::Vector3d(0.05, 0.02, 0.02));
  const ObjectRayCaster rays(slab);
  const GripperCollisionChecker checker(slab, rays, {});
  GraspHypothesis h{TopDown(Eigen::Vector3d(0.03, 0.0, 0.03)), 0.06, 0, 4, false};
  EXPECT_EQ(CheckHypothesis(h, checker, rays, {}).verdict, HypothesisVerdict::kOneFingerCollides);
}

TEST(HypothesisCheck, TooWideForTheStroke) {
  const TriangleMesh block = Block();
  const ObjectRayCaster rays(block);
  const GripperCollisionChecker checker(block, rays, {});
  GraspHypothesis h{TopDown(Eigen::Vector3d(0, 0, 0.03)), 0.111, 0, 4, false};
  const HypothesisCheck r = CheckHypothesis(h, checker, rays, {});
  EXPECT_EQ(r.verdict, HypothesisVerdict::kTooWide);
  EXPECT_EQ(r.placements, 0);
}

TEST(GenerateHypotheses, OnePerFaceAxisPlacementDepthAndOffset) {
  OrientedBox box;
  box.X_FB = MakePose(AxisAngle(Eigen::Vector3d(1, 2, 3), 0.7), Eigen::Vector3d(0.1, 0.0, 0.05));
  box.half_extents = Eigen::Vector3d(0.03, 0.02, 0.01);
  HypothesisOptions o;
  o.rim_openings.clear();
  const HypothesisSet s = GenerateHypotheses({box}, o);
  EXPECT_EQ(s.exposed_faces, 6);
  ASSERT_EQ(s.hypotheses.size(), 6u * 2 * o.depths.size() * o.offsets);
  for (const GraspHypothesis& h : s.hypotheses) {
    const Eigen::Matrix3d R = h.X_OG.linear();
    EXPECT_NEAR((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
    // The approach is the inward normal of the hypothesis's face.
    const int k = h.face / 2;
    const double sign = h.face % 2 == 0 ? 1.0 : -1.0;
    EXPECT_NEAR(R.col(2).dot(-sign * box.axis(k)), 1.0, 1e-12);
    // The fingers close across the box: opening = extent along x_G + 2 clearances.
    const Eigen::Vector3d x_B = (box.X_FB.linear().transpose() * R.col(0)).cwiseAbs();
    int m = 0;
    x_B.maxCoeff(&m);
    EXPECT_NE(m, k);
    EXPECT_NEAR(h.opening, 2 * box.half_extents[m] + 2 * o.clearance, 1e-12);
    // The grasp centre lies within the box.
    EXPECT_TRUE(box.Contains(h.X_OG.translation(), 1e-12));
  }
  o.rim_openings = {0.03};
  const HypothesisSet with_rims = GenerateHypotheses({box}, o);
  EXPECT_GT(with_rims.hypotheses.size(), s.hypotheses.size());
}

// The WSG 50's stroke is 110 mm (datasheet): a 102 mm can fits with 4 mm on
// each side, less than the usual 5 mm clearance but more than the least.
TEST(GenerateHypotheses, ABoxNearTheStrokeIsStraddledWithThePadsFullyOpen) {
  OrientedBox box;
  HypothesisOptions o;
  o.rim_openings.clear();
  const double stroke = Wsg50Geometry().max_opening;
  for (const double width : {0.102, 0.106, 0.107}) {
    box.half_extents = Eigen::Vector3d(0.5 * width, 0.5 * width, 0.06);
    const HypothesisSet s = GenerateHypotheses({box}, o, stroke);
    int across = 0;  // hypotheses closing across the round body (x or y of the box)
    for (const GraspHypothesis& h : s.hypotheses) {
      if (std::abs(h.X_OG.linear().col(0).z()) > 0.5) continue;  // closing along the height
      ++across;
      if (width + 2 * o.min_clearance <= stroke) {
        EXPECT_NEAR(h.opening, stroke, 1e-12) << width;
      } else {
        EXPECT_NEAR(h.opening, width + 2 * o.clearance, 1e-12) << width;
        EXPECT_GT(h.opening, stroke);
      }
    }
    EXPECT_GT(across, 0);
  }
}

TEST(GenerateHypotheses, SkipsFacesHiddenByAnotherBox) {
  OrientedBox a, b;
  a.half_extents = b.half_extents = Eigen::Vector3d::Constant(0.02);
  b.X_FB = Translation(Eigen::Vector3d(0.04, 0, 0));  // shares a's +x face
  const HypothesisSet s = GenerateHypotheses({a, b}, {});
  EXPECT_EQ(s.hidden_faces, 2);
  EXPECT_EQ(s.exposed_faces, 10);
  HypothesisOptions no_depths;
  no_depths.depths.clear();
  EXPECT_THROW(GenerateHypotheses({a}, no_depths), ArgumentError);
}

}  // namespace
}  // namespace kg
