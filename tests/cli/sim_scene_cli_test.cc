// `kgrasp sim scene` end to end: a scene file and a bundle folder in, a PNG
// and an organised PCD out; bad input gives a clear error and no output.

#include <gtest/gtest.h>

#include <fstream>

#include "runtime/bundle/bundle_sections.h"
#include "runtime/bundle/bundle_writer.h"
#include "runtime/bundle/mesh_section.h"
#include "runtime/cloud_io/point_cloud_file.h"
#include "sim/scene/table_mesh.h"
#include "tests/testing/cli_run.h"
#include "tests/testing/test_paths.h"

namespace kg {
namespace {

using testing::CliResult;
using testing::RunCliMerged;

// A 10 cm box bundle named `name` in `dir`.
void WriteBoxBundle(const std::filesystem::path& dir, const std::string& name) {
  Table t;
  t.height = 0.1;
  t.thickness = 0.1;
  t.centre = Eigen::Vector2d::Zero();
  t.size = Eigen::Vector2d(0.1, 0.1);
  CollisionGeometry g;
  g.mesh = TableMesh(t);
  g.convex_pieces = {g.mesh};
  BundleMeta meta;
  meta.name = name;
  BundleWriter writer(dir / (name + ".h5"), meta);
  h5::Group section = writer.CreateSection(kCollisionSection);
  WriteCollisionGeometry(section, g);
  writer.Commit();
}

class SimSceneCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::FreshTempDir("sim_scene_cli");
    WriteBoxBundle(dir_, "box");
    std::ofstream(dir_ / "scene.json") << R"({"seed": 3, "objects": [
        {"name": "box", "position": [0.55, 0.0], "rpy": [0, 0, 0.4]},
        {"name": "box", "position": [0.45, 0.15]}]})";
  }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  std::filesystem::path dir_;
};

TEST_F(SimSceneCliTest, WritesPictureAndOrganisedCloud) {
  const CliResult r =
      RunCliMerged("sim scene --scene " + Path("scene.json") + " --bundles " + dir_.string() +
                   " --png " + Path("view.png") + " --pcd " + Path("view.pcd"));
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("object 1   box"), std::string::npos) << r.out;
  EXPECT_GT(std::filesystem::file_size(dir_ / "view.png"), 10000u);
  const PointCloud cloud = ReadPointCloud(dir_ / "view.pcd");
  EXPECT_EQ(cloud.width, 640);
  EXPECT_EQ(cloud.height, 480);
  EXPECT_GT(CountValid(cloud), 200000);
}

TEST_F(SimSceneCliTest, RandomSceneRoundTrip) {
  const CliResult r =
      RunCliMerged("sim scene --random box,box,box --seed 4 --no-noise --bundles " + dir_.string() +
                   " --save-scene " + Path("r.json") + " --pcd " + Path("r.ply") + " --units mm");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  // Rendering the saved scene again without noise gives the same cloud.
  const CliResult again =
      RunCliMerged("sim scene --scene " + Path("r.json") + " --no-noise --bundles " +
                   dir_.string() + " --pcd " + Path("again.ply") + " --units mm");
  ASSERT_EQ(again.exit_code, 0) << again.out;
  const PointCloud a = ReadPointCloud(dir_ / "r.ply", LengthUnit::kMillimetres);
  const PointCloud b = ReadPointCloud(dir_ / "again.ply", LengthUnit::kMillimetres);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_GT(CountValid(a), 200000);
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.valid(i), b.valid(i)) << i;
    if (a.valid(i)) {
      ASSERT_LT((a.points.col(i) - b.points.col(i)).norm(), 1e-5f) << i;
    }
  }
}

TEST_F(SimSceneCliTest, BadInputFailsClearlyWithoutOutput) {
  std::ofstream(dir_ / "typo.json") << R"({"objects": [{"name": "box", "postion": [0.5, 0]}]})";
  CliResult r = RunCliMerged("sim scene --scene " + Path("typo.json") + " --bundles " +
                             dir_.string() + " --png " + Path("a.png"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.out.find("typo.json: objects[0].postion: unknown field"), std::string::npos) << r.out;
  std::ofstream(dir_ / "mug.json") << R"({"objects": [{"name": "mug", "position": [0.5, 0]}]})";
  r = RunCliMerged("sim scene --scene " + Path("mug.json") + " --bundles " + dir_.string() +
                   " --png " + Path("a.png"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.out.find("mug.h5: no bundle for object 'mug'"), std::string::npos) << r.out;
  r = RunCliMerged("sim scene --random box --bundles " + dir_.string() + " --pcd " + Path("a.xyz"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.out.find("unknown point cloud extension"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "a.png"));
  EXPECT_FALSE(std::filesystem::exists(dir_ / "a.xyz"));
}

}  // namespace
}  // namespace kg
