// The whole grasp database on test solids and the shipped mug: every kept
// grasp is collision-free (checked without FCL: triangle-box separating axes
// and winding numbers), fits the stroke, is deterministic; the mug's handle
// gets its own box; corrupt meshes are rejected with a clear error.

#include "grasp_db/database/grasp_database.h"

#include <gtest/gtest.h>

#include <cmath>

#include "models/kitchenware.h"
#include "runtime/common/error.h"
#include "tests/testing/grasp_test_shapes.h"

namespace kg {
namespace {

// Separating-axis test of a triangle against a box (Akenine-Moeller's 13 axes).
bool TriangleOverlapsBox(const OrientedBox& box_O, const Eigen::Vector3d& a_O,
                         const Eigen::Vector3d& b_O, const Eigen::Vector3d& c_O) {
  const Pose X_BO = box_O.X_FB.inverse();
  const Eigen::Vector3d v[3] = {X_BO * a_O, X_BO * b_O, X_BO * c_O};
  const Eigen::Vector3d& h = box_O.half_extents;
  auto separated = [&](const Eigen::Vector3d& axis) {
    if (axis.squaredNorm() < 1e-20) return false;
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& p : v) {
      lo = std::min(lo, p.dot(axis));
      hi = std::max(hi, p.dot(axis));
    }
    const double r = h.dot(axis.cwiseAbs());
    return lo > r || hi < -r;
  };
  const Eigen::Vector3d e[3] = {v[1] - v[0], v[2] - v[1], v[0] - v[2]};
  for (int k = 0; k < 3; ++k) {
    if (separated(Eigen::Vector3d::Unit(k))) return false;
    for (int j = 0; j < 3; ++j) {
      if (separated(Eigen::Vector3d::Unit(k).cross(e[j]))) return false;
    }
  }
  return !separated(e[0].cross(e[1]));
}

bool BoxHitsMesh(const OrientedBox& box_O, const TriangleMesh& mesh) {
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f) {
    if (TriangleOverlapsBox(box_O, mesh.corner(f, 0), mesh.corner(f, 1), mesh.corner(f, 2)))
      return true;
  }
  return false;
}

void ExpectEveryGraspFree(const TriangleMesh& mesh, const GraspDatabase& db,
                          const Wsg50Geometry& gripper, double standoff) {
  for (size_t i = 0; i < db.grasps.size(); ++i) {
    const Grasp& g = db.grasps[i];
    EXPECT_GT(g.opening, 0.0) << "grasp " << i;
    EXPECT_LE(g.opening, gripper.max_opening) << "grasp " << i;
    EXPECT_GT(g.width, 0.0) << "grasp " << i;
    EXPECT_LE(g.width, g.opening) << "grasp " << i;
    for (Finger f : {Finger::kA, Finger::kB}) {
      const OrientedBox finger = gripper.FingerBox(f, g.opening, standoff).Transformed(g.X_OG);
      EXPECT_FALSE(BoxHitsMesh(finger, mesh)) << "grasp " << i << " finger " << static_cast<int>(f);
      EXPECT_LT(WindingNumber(mesh, finger.center()), 0.5) << "grasp " << i << " finger inside";
    }
    EXPECT_FALSE(BoxHitsMesh(gripper.PalmBox(standoff).Transformed(g.X_OG), mesh)) << "grasp " << i;
    if (i > 0) {
      EXPECT_LE(g.score, db.grasps[i - 1].score);
    }
  }
}

TEST(GraspDatabase, LShapeGraspsAreCollisionFreeAndWithinTheStroke) {
  const TriangleMesh l = testing::LShapeMesh(0.1, 0.025, 0.03);
  const GraspDatabaseOptions o;
  const GraspDatabase db = BuildGraspDatabase(l, "L", o);
  EXPECT_EQ(db.summary.boxes, 2);
  ASSERT_GT(db.summary.kept, 10);
  EXPECT_GT(db.summary.force_closure, 0);
  EXPECT_EQ(db.summary.kept, static_cast<int>(db.grasps.size()));
  EXPECT_EQ(db.summary.hypotheses, db.summary.kept + db.summary.duplicates + db.summary.too_wide +
                                       db.summary.palm_collides + db.summary.both_fingers +
                                       db.summary.one_finger + db.summary.no_contact +
                                       db.summary.steep_contact);
  ExpectEveryGraspFree(l, db, o.gripper, o.check.standoff);
  // Contacts lie on the surface (within 2 mm), with outward normals: just
  // behind a contact is inside the L, just in front of it outside.
  for (const Grasp& g : db.grasps.grasps()) {
    for (const auto& [p, n] :
         {std::pair{g.contact_a_O, g.normal_a_O}, std::pair{g.contact_b_O, g.normal_b_O}}) {
      EXPECT_GT(WindingNumber(l, p - 0.002 * n), 0.5);
      EXPECT_LT(WindingNumber(l, p + 0.002 * n), 0.5);
    }
  }
}

TEST(GraspDatabase, MugGraspsAreCollisionFreeAndItsHandleHasABox) {
  const KitchenObject mug = MakeKitchenObject("mug");
  const GraspDatabaseOptions o;
  const GraspDatabase db = BuildGraspDatabase(mug.mesh, "mug", o);
  ASSERT_GE(db.summary.boxes, 2);
  // The handle sits on +x outside the body (radius nominal_diameter / 2):
  // some box lies beyond the body's radius and is much smaller than the body's box.
  const double radius = 0.5 * mug.nominal_diameter;
  double largest = 0.0;
  for (const OrientedBox& b : db.grasps.boxes()) largest = std::max(largest, b.volume());
  int handle_boxes = 0;
  for (const OrientedBox& b : db.grasps.boxes()) {
    if (b.center().x() > radius && std::abs(b.center().y()) < 0.01 && b.volume() < 0.2 * largest)
      ++handle_boxes;
  }
  EXPECT_GE(handle_boxes, 1);
  ASSERT_GE(db.summary.kept, 10);
  ExpectEveryGraspFree(mug.mesh, db, o.gripper, o.check.standoff);
  // Top-down grasps (approach -z_O) exist, as a table-top pick needs.
  int top_down = 0;
  for (const Grasp& g : db.grasps.grasps())
    top_down += g.force_closure && g.approach_O().z() < -0.99;
  EXPECT_GE(top_down, 3);
}

// A dinner plate on a table: no grasp may put a gripper part below the
// table (the plane of the plate's base), and the rim is pinched from above,
// one finger inside the rim and one outside, some tilted so that the outer
// fingertip reaches under the rim's edge.
TEST(GraspDatabase, PlateGetsRimPinchesFromAboveClearOfTheTable) {
  const KitchenObject plate = MakeKitchenObject("plate");
  const GraspDatabaseOptions o;
  const GraspDatabase db = BuildGraspDatabase(plate.mesh, "plate", o);
  ASSERT_GE(db.summary.kept, 10);
  EXPECT_GT(db.summary.retreated, 0);
  ExpectEveryGraspFree(plate.mesh, db, o.gripper, o.check.standoff);
  const double table_z = plate.mesh.vertices.row(2).minCoeff();
  const double rim_r = plate.mesh.vertices.topRows<2>().colwise().norm().maxCoeff();
  int straddling = 0, tilted = 0;
  for (const Grasp& g : db.grasps.grasps()) {
    for (const OrientedBox& part : {o.gripper.PalmBox(o.check.standoff),
                                    o.gripper.FingerBox(Finger::kA, g.opening, o.check.standoff),
                                    o.gripper.FingerBox(Finger::kB, g.opening, o.check.standoff)}) {
      const Eigen::Matrix<double, 3, 8> corners = g.X_OG * part.Corners();
      EXPECT_GE(corners.row(2).minCoeff(), table_z + o.support_clearance - 1e-9);
    }
    const Eigen::Vector3d approach = g.X_OG.linear().col(2);
    if (approach.z() > -0.7) continue;
    // Pads at x_G = -/+ opening/2 on either side of the rim's outer edge.
    const Eigen::Vector3d centre = g.X_OG.translation();
    const Eigen::Vector3d x = g.X_OG.linear().col(0);
    const double ra = (centre - 0.5 * g.opening * x).head<2>().norm();
    const double rb = (centre + 0.5 * g.opening * x).head<2>().norm();
    if (std::min(ra, rb) < rim_r && std::max(ra, rb) > rim_r) {
      ++straddling;
      if (approach.z() > -0.99) ++tilted;
    }
  }
  EXPECT_GE(straddling, 10);
  EXPECT_GE(tilted, 5);
}

// Without the support plane the plate keeps side grasps that close
// vertically, whose palm would go through the table.
TEST(GraspDatabase, SupportPlaneDropsGraspsThroughTheTable) {
  const KitchenObject plate = MakeKitchenObject("plate");
  GraspDatabaseOptions o;
  o.on_support = false;
  const GraspDatabase db = BuildGraspDatabase(plate.mesh, "plate", o);
  int below = 0;
  for (const Grasp& g : db.grasps.grasps()) {
    const Eigen::Matrix<double, 3, 8> corners = g.X_OG * o.gripper.PalmBox(0.0).Corners();
    below += corners.row(2).minCoeff() < 0.0;
  }
  EXPECT_GT(below, 0);
}

TEST(GraspDatabase, DeterministicForASeed) {
  const TriangleMesh l = testing::LShapeMesh(0.1, 0.025, 0.03);
  const GraspDatabase a = BuildGraspDatabase(l, "L", {}), b = BuildGraspDatabase(l, "L", {});
  ASSERT_EQ(a.grasps.size(), b.grasps.size());
  for (size_t i = 0; i < a.grasps.size(); ++i) {
    EXPECT_TRUE(a.grasps[i].X_OG.isApprox(b.grasps[i].X_OG, 0.0));
    EXPECT_EQ(a.grasps[i].score, b.grasps[i].score);
  }
}

TEST(GraspDatabase, CorruptMeshesGiveAClearError) {
  const TriangleMesh box =
      testing::BoxMesh(Eigen::Vector3d(0, 0, 0.02), Eigen::Vector3d::Constant(0.02));
  auto message = [](const TriangleMesh& m) -> std::string {
    try {
      BuildGraspDatabase(m, "bad.obj", {});
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_NE(message(TriangleMesh{}).find("bad.obj: mesh has no triangles"), std::string::npos);
  TriangleMesh nan = box;
  nan.vertices(1, 3) = NAN;
  EXPECT_NE(message(nan).find("vertex 3 is not finite"), std::string::npos);
  TriangleMesh index = box;
  index.faces(2, 5) = 99;
  EXPECT_NE(message(index).find("face 5 refers to vertex 99 of 8"), std::string::npos);
  TriangleMesh open = box;
  open.faces.conservativeResize(3, open.num_faces() - 1);
  EXPECT_NE(message(open).find("not closed: 3 boundary edges"), std::string::npos);
  TriangleMesh flipped = box;
  flipped.faces.row(1).swap(flipped.faces.row(2));
  EXPECT_NE(message(flipped).find("non-positive volume"), std::string::npos);
  TriangleMesh one_flipped = box;
  std::swap(one_flipped.faces(1, 0), one_flipped.faces(2, 0));
  EXPECT_NE(message(one_flipped).find("inconsistently oriented"), std::string::npos);
}

TEST(GraspDatabase, RejectsInvalidOptions) {
  const TriangleMesh box =
      testing::BoxMesh(Eigen::Vector3d(0, 0, 0.02), Eigen::Vector3d::Constant(0.02));
  GraspDatabaseOptions o;
  o.quality.friction = 0.0;
  EXPECT_THROW(BuildGraspDatabase(box, "box", o), ArgumentError);
  o = {};
  o.gripper.max_opening = 0.2;  // wider than the palm holds
  EXPECT_THROW(BuildGraspDatabase(box, "box", o), ArgumentError);
}

}  // namespace
}  // namespace kg
