// `kgrasp models` and `kgrasp mesh info`, run as a user would: bundles
// round-trip bit-exact, bad input fails with a clear message and a non-zero
// exit code.

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "models/kitchenware.h"
#include "models/mesh_export.h"
#include "models/mesh_import.h"
#include "runtime/bundle/bundle_reader.h"
#include "runtime/bundle/bundle_sections.h"
#include "runtime/bundle/mesh_section.h"
#include "tests/testing/cli_run.h"
#include "tests/testing/test_paths.h"

namespace kg {
namespace {

namespace fs = std::filesystem;

using testing::CliResult;
using testing::RunCliMerged;

class ModelsCli : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(KG_CLI)) << "build the kgrasp target first: " << KG_CLI;
  }
};

TEST_F(ModelsCli, BundlesRoundTripBitExact) {
  const fs::path dir = testing::FreshTempDir("models_cli");
  const CliResult run =
      RunCliMerged("models -o " + (dir / "meshes").string() +
                   " --objects mug,wine_glass --bundles " + (dir / "bundles").string());
  ASSERT_EQ(run.exit_code, 0) << run.out;
  EXPECT_NE(run.out.find("wine_glass"), std::string::npos) << run.out;
  for (const std::string name : {"mug", "wine_glass"}) {
    const KitchenObject obj = MakeKitchenObject(name);
    const BundleReader reader(dir / "bundles" / (name + ".h5"));
    EXPECT_EQ(reader.meta().name, name);
    EXPECT_EQ(reader.meta().symmetry, obj.symmetry);
    EXPECT_EQ(reader.meta().source_hash, obj.spec_hash);
    EXPECT_EQ(reader.meta().build_params, obj.spec_json);
    const CollisionGeometry g = ReadCollisionGeometry(reader.Section(kCollisionSection));
    EXPECT_EQ(g.mesh.vertices, obj.mesh.vertices);  // exact equality of every double
    EXPECT_EQ(g.mesh.faces, obj.mesh.faces);
    ASSERT_EQ(g.convex_pieces.size(), obj.convex_pieces.size());
    for (size_t k = 0; k < g.convex_pieces.size(); ++k) {
      EXPECT_EQ(g.convex_pieces[k].vertices, obj.convex_pieces[k].vertices) << "piece " << k;
      EXPECT_EQ(g.convex_pieces[k].faces, obj.convex_pieces[k].faces) << "piece " << k;
    }
    // The OBJ files load back as the same closed mesh and pieces.
    const ImportedMesh mesh = ImportMesh(dir / "meshes" / (name + ".obj"));
    EXPECT_TRUE(mesh.report.topology.watertight());
    EXPECT_EQ(mesh.report.topology.triangles, obj.mesh.num_faces());
    const ImportedMesh pieces = ImportMesh(dir / "meshes" / (name + "_pieces.obj"));
    EXPECT_EQ(pieces.report.source_meshes, static_cast<std::int64_t>(obj.convex_pieces.size()));
  }
  EXPECT_FALSE(fs::exists(dir / "bundles" / "soda_can.h5"));
}

TEST_F(ModelsCli, UnknownObjectFailsWithoutWriting) {
  const fs::path dir = testing::FreshTempDir("models_cli_bad");
  const CliResult run =
      RunCliMerged("models -o " + (dir / "out").string() + " --objects mug,teapot");
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.out.find("teapot"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("wine_glass"), std::string::npos) << run.out;  // lists the valid names
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST_F(ModelsCli, MeshInfoReportsAGoodFile) {
  const fs::path dir = testing::FreshTempDir("mesh_info_good");
  WriteMeshFile(dir / "bowl_mm.stl", Scaled(MakeKitchenObject("bowl").mesh, 1000.0),
                MeshFileFormat::kStl);
  const CliResult mm =
      RunCliMerged("mesh info " + (dir / "bowl_mm.stl").string() + " --units mm --json");
  ASSERT_EQ(mm.exit_code, 0) << mm.out;
  const nlohmann::json j = nlohmann::json::parse(mm.out);
  EXPECT_TRUE(j["repair"]["after"]["closed"].get<bool>());
  EXPECT_EQ(j["repair"]["after"]["triangles"].get<std::int64_t>(),
            MakeKitchenObject("bowl").mesh.num_faces());
  EXPECT_EQ(j["repair"]["before"]["non_manifold_edges"].get<std::int64_t>(), 0);
  EXPECT_NEAR(j["frame"]["height_m"].get<double>(), 0.065, 0.2e-3);
  EXPECT_EQ(j["frame"]["symmetry"], "z");
  EXPECT_EQ(j["units"], "mm");
  EXPECT_FALSE(j["units_guessed"].get<bool>());
  // Without --units: guessed from the size, and said so.
  const CliResult guess = RunCliMerged("mesh info " + (dir / "bowl_mm.stl").string());
  EXPECT_EQ(guess.exit_code, 0) << guess.out;
  EXPECT_NE(guess.out.find("guessed mm"), std::string::npos) << guess.out;
  // Told the wrong unit: an error naming the unit that fits.
  const CliResult m = RunCliMerged("mesh info " + (dir / "bowl_mm.stl").string() + " --units m");
  EXPECT_EQ(m.exit_code, 1) << m.out;
  EXPECT_NE(m.out.find("--units mm"), std::string::npos) << m.out;
}

// The three commands that read a user's mesh judge it alike: an open can that
// hole filling cannot close is refused by each with --no-wrap, naming the flag.
TEST_F(ModelsCli, MeshInfoGraspdbAndBundleBuildShareTheClosednessRule) {
  const fs::path dir = testing::FreshTempDir("closedness_rule");
  const TriangleMesh can = MakeKitchenObject("soda_can").mesh;
  const double top = BoundingBox(can).max().z();
  TriangleMesh open;
  open.vertices = can.vertices;
  open.faces.resize(3, 0);
  for (Eigen::Index f = 0; f < can.num_faces(); ++f) {
    if ((can.corner(f, 0) + can.corner(f, 1) + can.corner(f, 2)).z() / 3.0 > top - 0.01) continue;
    open.faces.conservativeResize(3, open.num_faces() + 1);
    open.faces.col(open.num_faces() - 1) = can.faces.col(f);
  }
  const std::string file = (dir / "open_can.obj").string();
  WriteMeshFile(file, open, MeshFileFormat::kObj);
  for (const std::string& command :
       {"mesh info " + file, "graspdb build --mesh " + file + " -o " + (dir / "g.h5").string(),
        "bundle build --mesh " + file + " -o " + (dir / "b.h5").string()}) {
    const CliResult r = RunCliMerged(command + " --no-wrap");
    EXPECT_EQ(r.exit_code, 1) << command << "\n" << r.out;
    EXPECT_NE(r.out.find(file + ": the mesh is not closed after repair"), std::string::npos)
        << command << "\n"
        << r.out;
    EXPECT_NE(r.out.find("--no-wrap"), std::string::npos) << r.out;
  }
  EXPECT_FALSE(fs::exists(dir / "g.h5"));
  EXPECT_FALSE(fs::exists(dir / "b.h5"));
}

TEST_F(ModelsCli, MeshInfoFailsOnCorruptEmptyAndMissingFiles) {
  const fs::path dir = testing::FreshTempDir("mesh_info_bad");
  std::string stl(80, ' ');
  const std::uint32_t n = 12;
  stl.append(reinterpret_cast<const char*>(&n), 4).append(100, '\0');
  std::ofstream(dir / "corrupt.stl", std::ios::binary) << stl;
  std::ofstream(dir / "empty.ply").close();
  const std::vector<std::pair<fs::path, std::string>> cases = {{dir / "corrupt.stl", "truncated"},
                                                               {dir / "empty.ply", "empty"},
                                                               {dir / "missing.obj", "not found"}};
  for (const auto& [file, what] : cases) {
    const CliResult r = RunCliMerged("mesh info " + file.string());
    EXPECT_EQ(r.exit_code, 1) << r.out;
    EXPECT_NE(r.out.find("error"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(file.string()), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(what), std::string::npos) << r.out;
  }
  EXPECT_NE(RunCliMerged("mesh info " + (dir / "corrupt.stl").string() + " --units inch").exit_code,
            0);
}

}  // namespace
}  // namespace kg
