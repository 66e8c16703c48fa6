// Mesh files: the writers and the assimp import round-trip; units, warnings
// and clear errors on bad files.

#include "models/mesh_import.h"

#include <gtest/gtest.h>

#include <fstream>

#include "models/kitchenware.h"
#include "models/mesh_export.h"
#include "runtime/common/error.h"
#include "tests/testing/test_paths.h"

namespace kg {
namespace {

namespace fs = std::filesystem;

void WriteBytes(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
}

// Largest distance from a vertex of `a` to the nearest vertex of `b` (brute force).
double MaxNearestDistance(const TriangleMesh& a, const TriangleMesh& b) {
  double worst = 0.0;
  for (Eigen::Index i = 0; i < a.num_vertices(); ++i) {
    worst = std::max(worst, (b.vertices.colwise() - a.vertices.col(i)).colwise().norm().minCoeff());
  }
  return worst;
}

// Expects ImportMesh(path) to throw kg::InputError whose message names the
// file and contains `what`.
void ExpectImportError(const fs::path& path, const std::string& what) {
  try {
    ImportMesh(path);
    ADD_FAILURE() << "expected kg::InputError for " << path;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
  }
}

class RoundTrip : public ::testing::TestWithParam<MeshFileFormat> {};

TEST_P(RoundTrip, GivesTheSameClosedMeshBack) {
  const KitchenObject mug = MakeKitchenObject("mug");
  const fs::path dir = testing::FreshTempDir("mesh_roundtrip");
  const char* ext = GetParam() == MeshFileFormat::kObj   ? "obj"
                    : GetParam() == MeshFileFormat::kStl ? "stl"
                                                         : "ply";
  const fs::path file = dir / (std::string("mug.") + ext);
  WriteMeshFile(file, mug.mesh, GetParam());
  const ImportedMesh in = ImportMesh(file);
  const MeshImportReport& r = in.report;
  EXPECT_EQ(r.format, ext);
  EXPECT_EQ(r.topology.triangles, mug.mesh.num_faces());
  // STL repeats every corner: merging must reconnect them.
  EXPECT_EQ(r.topology.vertices, mug.mesh.num_vertices());
  EXPECT_TRUE(r.topology.watertight());
  EXPECT_EQ(r.topology.components, 1);
  EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
  // assimp holds coordinates as float: agreement to float precision.
  EXPECT_LT(MaxNearestDistance(in.mesh, mug.mesh), 1e-7);
  EXPECT_LT(MaxNearestDistance(mug.mesh, in.mesh), 1e-7);
  EXPECT_NEAR(r.signed_volume / SignedVolume(mug.mesh), 1.0, 1e-5);
  EXPECT_TRUE(r.bounding_box.isApprox(BoundingBox(mug.mesh), 1e-6));
  for (const auto& e : fs::directory_iterator(dir)) {
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos)
        << e.path() << " left behind";
  }
}

INSTANTIATE_TEST_SUITE_P(Formats, RoundTrip,
                         ::testing::Values(MeshFileFormat::kObj, MeshFileFormat::kPlyAscii,
                                           MeshFileFormat::kPlyBinary, MeshFileFormat::kStl));

TEST(MeshImport, MillimetreFilesAreConvertedAndWrongUnitsWarn) {
  const KitchenObject glass = MakeKitchenObject("wine_glass");
  const fs::path dir = testing::FreshTempDir("mesh_units");
  const fs::path mm_file = dir / "glass_mm.stl", m_file = dir / "glass_m.obj";
  WriteMeshFile(mm_file, Scaled(glass.mesh, 1000.0), MeshFileFormat::kStl);
  WriteMeshFile(m_file, glass.mesh, MeshFileFormat::kObj);

  MeshImportOptions mm;
  mm.units = MeshUnits::kMillimetres;
  const ImportedMesh as_mm = ImportMesh(mm_file, mm);
  EXPECT_TRUE(as_mm.report.warnings.empty());
  EXPECT_NEAR(as_mm.report.bounding_diagonal, BoundingDiagonal(glass.mesh), 1e-6);
  EXPECT_LT(MaxNearestDistance(as_mm.mesh, glass.mesh), 1e-6);

  // The same millimetre file read as metres is 160 m tall: suspicious.
  const ImportedMesh as_m = ImportMesh(mm_file);
  ASSERT_EQ(as_m.report.warnings.size(), 1u);
  EXPECT_NE(as_m.report.warnings[0].find("millimetres"), std::string::npos)
      << as_m.report.warnings[0];
  // A metre file read as millimetres is 0.16 mm tall.
  const ImportedMesh tiny = ImportMesh(m_file, mm);
  ASSERT_EQ(tiny.report.warnings.size(), 1u);
  EXPECT_NE(tiny.report.warnings[0].find("metres"), std::string::npos) << tiny.report.warnings[0];
  EXPECT_THROW(ParseMeshUnits("inch"), ArgumentError);
  EXPECT_EQ(ParseMeshUnits("mm"), MeshUnits::kMillimetres);
}

TEST(MeshImport, ReportsHolesAndDegenerateFaces) {
  const fs::path dir = testing::FreshTempDir("mesh_defects");
  // A tetrahedron without its last face, plus a zero-area sliver on its own.
  WriteBytes(dir / "open.obj",
             "v 0 0 0\nv 0.1 0 0\nv 0 0.1 0\nv 0 0 0.1\nv 0.2 0 0\nv 0.3 0 0\nv 0.4 0 0\n"
             "f 1 3 2\nf 1 2 4\nf 2 3 4\nf 5 6 7\n");
  const MeshImportReport r = ImportMesh(dir / "open.obj").report;
  EXPECT_EQ(r.topology.triangles, 4);
  EXPECT_EQ(r.topology.boundary_edges, 3 + 3);
  EXPECT_EQ(r.topology.degenerate_faces, 1);
  EXPECT_FALSE(r.topology.watertight());
  EXPECT_EQ(r.topology.components, 2);
  EXPECT_EQ(r.warnings.size(), 2u);
  EXPECT_NEAR(r.bounding_box.max().x(), 0.4, 1e-7);
}

TEST(MeshImport, ReportsNonManifoldEdges) {
  const fs::path dir = testing::FreshTempDir("mesh_nonmanifold");
  // Three triangles sharing the edge 1-2.
  WriteBytes(dir / "fan.ply",
             "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float "
             "y\nproperty float z\n"
             "element face 3\nproperty list uchar int vertex_indices\nend_header\n"
             "0 0 0\n0.1 0 0\n0 0.1 0\n0 -0.1 0\n0 0 0.1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n");
  const MeshImportReport r = ImportMesh(dir / "fan.ply").report;
  EXPECT_EQ(r.topology.triangles, 3);
  EXPECT_EQ(r.topology.non_manifold_edges, 1);
  EXPECT_FALSE(r.topology.manifold());
}

TEST(MeshImport, BadFilesGiveClearErrors) {
  const fs::path dir = testing::FreshTempDir("mesh_bad");
  ExpectImportError(dir / "missing.stl", "not found");
  WriteBytes(dir / "empty.obj", "");
  ExpectImportError(dir / "empty.obj", "empty");
  WriteBytes(dir / "mesh.dae", "<COLLADA/>");
  ExpectImportError(dir / "mesh.dae", "unsupported");
  WriteBytes(dir / "words.obj", "this is not a mesh\njust words\n");
  ExpectImportError(dir / "words.obj", "no triangles");
  WriteBytes(dir / "noise.ply", std::string("\x01\x7f garbage \xff\xfe\x00\x13", 16));
  ExpectImportError(dir / "noise.ply", "cannot parse");
  // A binary STL whose header promises 1000 triangles but holds one.
  std::string stl(80, ' ');
  const std::uint32_t n = 1000;
  stl.append(reinterpret_cast<const char*>(&n), 4);
  stl.append(50, '\0');
  WriteBytes(dir / "truncated.stl", stl);
  ExpectImportError(dir / "truncated.stl", "promises 1000 triangles");
  WriteBytes(dir / "stub.stl", "not an stl");
  ExpectImportError(dir / "stub.stl", "84-byte header");
  // A PLY header that promises more vertices than the body holds.
  WriteBytes(dir / "short.ply",
             "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float "
             "y\nproperty float z\n"
             "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n");
  ExpectImportError(dir / "short.ply", "");
  EXPECT_THROW(ImportMesh(dir), InputError);  // a folder
}

// Found by mesh_fuzzer: a cube whose face list is text of another header.
// Assimp's loader makes faces of 0-2 indices out of most of it, and its
// triangulation then aborted the process on an assert. Now its validation
// runs first and refuses the empty faces.
TEST(MeshImport, AFaceListOfGarbageIsAnErrorNotAnAbort) {
  const fs::path dir = testing::FreshTempDir("mesh_garbage");
  std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\n"
      "property float z\nelement face 12\nproperty list uchar int vertex_indices\nend_header\n";
  for (int i = 0; i < 8; ++i) {
    ply += std::to_string(0.06 * (i & 1)) + " " + std::to_string(0.06 * ((i >> 1) & 1)) + " " +
           std::to_string(0.06 * ((i >> 2) & 1)) + "\n";
  }
  ply +=
      "t ascii 1.0\nelement ve0.ex 8\nproperty float x\nproperty float y\n"
      "property float z\nelement\n3 1 7 5\n";
  WriteBytes(dir / "garbage.ply", ply);
  try {
    ImportMesh(dir / "garbage.ply");
    ADD_FAILURE() << "expected kg::InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mNumIndices is 0"), std::string::npos) << e.what();
  }
}

TEST(MeshExport, ObjGroupsAndFormatsByExtension) {
  const KitchenObject cup = MakeKitchenObject("tapered_cup");
  const fs::path dir = testing::FreshTempDir("mesh_groups");
  std::vector<std::string> names;
  for (size_t k = 0; k < cup.convex_pieces.size(); ++k)
    names.push_back("piece_" + std::to_string(k));
  WriteObjGroups(dir / "pieces.obj", cup.convex_pieces, names);
  const MeshImportReport r = ImportMesh(dir / "pieces.obj").report;
  std::int64_t faces = 0;
  for (const auto& p : cup.convex_pieces) faces += p.num_faces();
  EXPECT_EQ(r.topology.triangles, faces);
  EXPECT_EQ(r.source_meshes, static_cast<std::int64_t>(cup.convex_pieces.size()));
  EXPECT_THROW(WriteObjGroups(dir / "bad.obj", cup.convex_pieces, {"one"}), ArgumentError);
  EXPECT_EQ(MeshFileFormatFor("a/b.STL"), MeshFileFormat::kStl);
  EXPECT_EQ(MeshFileFormatFor("b.ply"), MeshFileFormat::kPlyBinary);
  EXPECT_THROW(MeshFileFormatFor("b.3ds"), ArgumentError);
  EXPECT_THROW(WriteMeshFile(dir / "no_such_folder" / "x.obj", cup.mesh, MeshFileFormat::kObj),
               InputError);
}

}  // namespace
}  // namespace kg
