// Each repair step on a procedural object broken in one known way: the
// report counts the step, and the result is closed with the object's volume.

#include "models/repair/mesh_repair.h"

#include <gtest/gtest.h>

#include "models/kitchenware.h"
#include "runtime/common/error.h"

namespace kg {
namespace {

TriangleMesh Can() { return MakeKitchenObject("soda_can").mesh; }

// Appends face (a, b, c).
void AddFace(TriangleMesh* m, int a, int b, int c) {
  m->faces.conservativeResize(3, m->num_faces() + 1);
  m->faces.col(m->num_faces() - 1) = Eigen::Vector3i(a, b, c);
}

// The faces of `m` without those listed.
TriangleMesh WithoutFaces(const TriangleMesh& m, const std::vector<Eigen::Index>& drop) {
  TriangleMesh out;
  out.vertices = m.vertices;
  out.faces.resize(3, 0);
  for (Eigen::Index f = 0; f < m.num_faces(); ++f) {
    if (std::find(drop.begin(), drop.end(), f) != drop.end()) continue;
    out.faces.conservativeResize(3, out.num_faces() + 1);
    out.faces.col(out.num_faces() - 1) = m.faces.col(f);
  }
  return out;
}

void ExpectClosedWithVolume(const RepairedMesh& r, double volume, double rel) {
  EXPECT_TRUE(r.report.after.watertight()) << r.report.BriefReport();
  EXPECT_TRUE(AnalyzeTopology(r.mesh).watertight());
  EXPECT_NEAR(SignedVolume(r.mesh), volume, rel * volume) << r.report.BriefReport();
}

TEST(MeshRepair, ACleanClosedMeshIsUntouched) {
  const TriangleMesh can = Can();
  const RepairedMesh r = RepairMesh(can, "can");
  EXPECT_TRUE(r.report.untouched()) << r.report.BriefReport();
  EXPECT_EQ(r.mesh.num_faces(), can.num_faces());
  EXPECT_EQ(r.report.BriefReport(), "nothing: the mesh is closed");
}

TEST(MeshRepair, WeldsSeamsWhoseCopiesDifferByRoundOff) {
  // Every face with its own three corners (as STL stores them), moved by 1e-7 m.
  const TriangleMesh can = Can();
  TriangleMesh soup;
  soup.vertices.resize(3, 3 * can.num_faces());
  soup.faces.resize(3, can.num_faces());
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jitter(-1e-7, 1e-7);
  for (Eigen::Index f = 0; f < can.num_faces(); ++f) {
    for (int k = 0; k < 3; ++k) {
      soup.vertices.col(3 * f + k) =
          can.corner(f, k) + Eigen::Vector3d(jitter(rng), jitter(rng), jitter(rng));
      soup.faces(k, f) = static_cast<int>(3 * f + k);
    }
  }
  ASSERT_GT(AnalyzeTopology(soup).boundary_edges, 0);
  const RepairedMesh r = RepairMesh(soup, "soup");
  EXPECT_EQ(r.report.vertices_welded, soup.num_vertices() - can.num_vertices());
  EXPECT_EQ(r.mesh.num_vertices(), can.num_vertices());
  EXPECT_FALSE(r.report.wrapped);
  ExpectClosedWithVolume(r, SignedVolume(can), 1e-6);
}

TEST(MeshRepair, DropsDegenerateAndDuplicateFaces) {
  TriangleMesh m = Can();
  const Eigen::Vector3i f0 = m.faces.col(0);
  AddFace(&m, f0(0), f0(1), f0(2));  // duplicate
  AddFace(&m, f0(0), f0(0), f0(1));  // repeated vertex
  ASSERT_FALSE(AnalyzeTopology(m).watertight());
  const RepairedMesh r = RepairMesh(m, "can");
  EXPECT_EQ(r.report.duplicate_faces_removed, 1);
  EXPECT_GE(r.report.degenerate_faces_removed, 1);
  ExpectClosedWithVolume(r, SignedVolume(Can()), 1e-6);
}

TEST(MeshRepair, OrientsFacesConsistentlyAndOutward) {
  TriangleMesh m = Can();
  for (Eigen::Index f = 0; f < m.num_faces(); f += 7) std::swap(m.faces(1, f), m.faces(2, f));
  ASSERT_GT(AnalyzeTopology(m).misoriented_edges, 0);
  const RepairedMesh r = RepairMesh(m, "can");
  EXPECT_GT(r.report.faces_reoriented, 0);
  ExpectClosedWithVolume(r, SignedVolume(Can()), 1e-6);

  TriangleMesh inside_out = Can();
  inside_out.faces.row(1).swap(inside_out.faces.row(2));
  ASSERT_LT(SignedVolume(inside_out), 0.0);
  const RepairedMesh o = RepairMesh(inside_out, "can");
  EXPECT_TRUE(o.report.flipped_outward);
  ExpectClosedWithVolume(o, SignedVolume(Can()), 1e-6);
}

TEST(MeshRepair, SplitsANonManifoldFinOff) {
  // A third face on an edge of the surface: a fin, made of a new vertex.
  TriangleMesh m = Can();
  const Eigen::Vector3i f0 = m.faces.col(0);
  m.vertices.conservativeResize(3, m.num_vertices() + 1);
  m.vertices.col(m.num_vertices() - 1) =
      0.5 * (m.vertices.col(f0(0)) + m.vertices.col(f0(1))) + Eigen::Vector3d(0.0, 0.0, 0.01);
  AddFace(&m, f0(1), f0(0), static_cast<int>(m.num_vertices() - 1));
  ASSERT_GT(AnalyzeTopology(m).non_manifold_edges, 0);
  const RepairedMesh r = RepairMesh(m, "can");
  EXPECT_GT(r.report.non_manifold_splits + r.report.small_components_removed, 0)
      << r.report.BriefReport();
  EXPECT_FALSE(r.report.wrapped);
  ExpectClosedWithVolume(r, SignedVolume(Can()), 1e-6);
}

TEST(MeshRepair, FillsSmallHoles) {
  const TriangleMesh can = Can();
  const TriangleMesh holed = WithoutFaces(can, {10, 500});
  ASSERT_GT(AnalyzeTopology(holed).boundary_edges, 0);
  const RepairedMesh r = RepairMesh(holed, "can");
  EXPECT_EQ(r.report.holes_filled, 2);
  EXPECT_FALSE(r.report.wrapped);
  ExpectClosedWithVolume(r, SignedVolume(can), 1e-3);
}

TEST(MeshRepair, WrapsWhatCannotBeClosedOrRefusesWhenTold) {
  // The can without its top: an open cup that hole filling must not close.
  const TriangleMesh can = Can();
  const double top = BoundingBox(can).max().z();
  std::vector<Eigen::Index> lid;
  for (Eigen::Index f = 0; f < can.num_faces(); ++f) {
    const double z = (can.corner(f, 0) + can.corner(f, 1) + can.corner(f, 2)).z() / 3.0;
    if (z > top - 0.01) lid.push_back(f);
  }
  const TriangleMesh open = WithoutFaces(can, lid);
  MeshRepairOptions options;
  options.max_hole_size_rel = 0.05;  // the lid's opening is larger
  options.wrap_alpha_rel = 0.05;     // coarse: seconds, not tens of seconds
  options.wrap_offset_rel = 0.005;
  const RepairedMesh r = RepairMesh(open, "open_can", options);
  EXPECT_TRUE(r.report.wrapped);
  EXPECT_GT(r.report.holes_left, 0);
  EXPECT_TRUE(r.report.after.watertight());
  EXPECT_GT(SignedVolume(r.mesh), 0.0);
  EXPECT_NE(r.report.BriefReport().find("alpha wrap"), std::string::npos);

  options.allow_wrap = false;
  try {
    RepairMesh(open, "open_can.ply", options);
    ADD_FAILURE() << "expected kg::InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("open_can.ply"), std::string::npos) << what;
    EXPECT_NE(what.find("not closed"), std::string::npos) << what;
    EXPECT_NE(what.find("--no-wrap"), std::string::npos) << what;
  }
}

// Found by mesh_fuzzer: a lone triangle, closed by hole filling into two
// back-to-back faces that the sliver step then removes. The empty mesh has
// no border; CGAL's orientation crashed on it. It is wrapped instead.
TEST(MeshRepair, AMeshThatRepairEmptiesIsWrappedNotOriented) {
  TriangleMesh triangle;
  triangle.vertices.resize(3, 3);
  triangle.vertices << 0, 0.06, 0, 0, 0, 0.06, 0, 0, 0;
  AddFace(&triangle, 0, 1, 2);
  MeshRepairOptions options;
  options.wrap_alpha_rel = 0.05;
  options.wrap_offset_rel = 0.005;
  const RepairedMesh r = RepairMesh(triangle, "triangle", options);
  EXPECT_TRUE(r.report.wrapped);
  EXPECT_TRUE(r.report.after.watertight());
}

// Found by the mesh_fuzzer campaign: faces that all repeat a corner left
// CGAL's wrap an empty soup, and it crashed.
TEST(MeshRepair, FacesWithoutThreeDistinctCornersAreAnInputError) {
  TriangleMesh slivers;
  slivers.vertices.resize(3, 3);
  slivers.vertices << 0, 0.06, 0, 0, 0, 0.06, 0, 0, 0;
  AddFace(&slivers, 0, 0, 1);
  AddFace(&slivers, 1, 2, 2);
  try {
    RepairMesh(slivers, "slivers.obj");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("slivers.obj: no face has three distinct corners"),
              std::string::npos)
        << e.what();
  }
}

TEST(MeshRepair, RejectsBadOptions) {
  MeshRepairOptions o;
  o.wrap_offset_rel = o.wrap_alpha_rel;
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_THROW(RepairMesh(Can(), "can", o), ArgumentError);
  EXPECT_THROW(RepairMesh(TriangleMesh{}, "empty"), ArgumentError);
}

}  // namespace
}  // namespace kg
