// `kgrasp detect` end to end: bundles with a ppf section, a PCD or PLY cloud
// in metres or millimetres, with or without a table, or a depth PNG with its
// intrinsics; the JSON report; clear errors for clouds without a valid point
// and viewpoints under the table.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "learn/ppf/ppf_model_builder.h"
#include "runtime/bundle/bundle_sections.h"
#include "runtime/bundle/bundle_writer.h"
#include "runtime/cloud_io/depth_image.h"
#include "runtime/cloud_io/point_cloud_file.h"
#include "runtime/ppf/ppf_model_io.h"
#include "sim/camera/sim_camera.h"
#include "sim/scene/camera_placement.h"
#include "tests/testing/cli_run.h"
#include "tests/testing/ppf_test_shapes.h"
#include "tests/testing/test_paths.h"

namespace kg {
namespace {

namespace fs = std::filesystem;

using testing::CliResult;
using testing::RunCli;

void WriteBundle(const fs::path& path, const std::string& name, const TriangleMesh& mesh,
                 Symmetry symmetry) {
  PpfBuildOptions o;
  o.sampling_step_rel = 0.06;
  const PpfBuildResult r = BuildPpfModel(mesh, symmetry, name, o);
  BundleMeta meta;
  meta.name = name;
  meta.symmetry = symmetry;
  BundleWriter w(path, meta);
  h5::Group g = w.CreateSection(kPpfSection);
  WritePpfModel(g, r.model);
  w.Commit();
}

class DetectCli : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(KG_CLI)) << "build the kgrasp target first: " << KG_CLI;
    dir_ = testing::FreshTempDir("detect_cli");
    fs::create_directory(dir_ / "bundles");
    WriteBundle(dir_ / "bundles" / "frustum.h5", "frustum", testing::MakeFrustum(0.03, 0.042, 0.10),
                Symmetry::kContinuousZ);
    WriteBundle(dir_ / "bundles" / "prism.h5", "prism", testing::MakeIrregularPrism(),
                Symmetry::kNone);
  }
  fs::path dir_;
};

// A cut-out object (no table), as a user's PLY in millimetres.
TEST_F(DetectCli, DetectsAnObjectInACloudWithoutTable) {
  const TriangleMesh prism = testing::MakeIrregularPrism();
  const Pose X_CO =
      MakePose(AxisAngle(Eigen::Vector3d(1, 2, 3), 1.1), Eigen::Vector3d(0.02, 0.01, 0.7));
  const Surflets s = testing::VisibleSurflets(prism, X_CO.inverse().translation(), X_CO, 4000, 1);
  PointCloud cloud;
  cloud.points = s.points.cast<float>();
  cloud.width = static_cast<int>(cloud.points.cols());
  CloudWriteOptions w;
  w.unit = LengthUnit::kMillimetres;
  WritePointCloud(dir_ / "prism_mm.ply", cloud, w);
  const CliResult r = RunCli("detect --bundles " + (dir_ / "bundles").string() + " --cloud " +
                                 (dir_ / "prism_mm.ply").string() + " --json",
                             dir_);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["units"], "mm");
  EXPECT_EQ(j["table"]["status"], "no plane");
  ASSERT_EQ(j["clusters"].size(), 1u);
  const auto& d = j["clusters"][0]["detection"];
  ASSERT_FALSE(d.is_null()) << r.out;
  EXPECT_EQ(d["object"], "prism");
  const auto& t = d["X_SO"]["translation"];
  const Eigen::Vector3d got(t[0], t[1], t[2]);
  EXPECT_LT((got - X_CO.translation()).norm(), 0.003) << r.out;
}

TEST_F(DetectCli, BadInputGivesAClearErrorAndNonZeroExit) {
  CliResult r = RunCli("detect --bundles " + (dir_ / "bundles").string() + " --cloud " +
                           (dir_ / "missing.pcd").string(),
                       dir_);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("missing.pcd"), std::string::npos) << r.err;
  fs::create_directory(dir_ / "none");
  r = RunCli("detect --bundles " + (dir_ / "none").string() + " --cloud " +
                 (dir_ / "missing.pcd").string(),
             dir_);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("no bundle with a ppf section"), std::string::npos) << r.err;
  r = RunCli("detect --bundles " + (dir_ / "bundles").string() + " --cloud x.pcd --units inch",
             dir_);
  EXPECT_NE(r.exit_code, 0);
}

// A frustum on the table, seen by the simulated Xtion, as a depth PNG in
// millimetres with its intrinsics and as a PCD: the same report from both.
TEST_F(DetectCli, ReadsADepthImageAndReportsJson) {
  Scene scene;
  scene.X_WC = DefaultCameraPose(scene.table, scene.X_WB);
  SceneObject object;
  object.name = "frustum";
  object.geometry.mesh = testing::MakeFrustum(0.03, 0.042, 0.10);
  object.X_WO = Translation(
      Eigen::Vector3d(scene.table.centre.x(), scene.table.centre.y(), scene.table.height));
  scene.objects.push_back(object);
  SimCamera camera(scene, SimCameraOptions{});
  PointCloud cloud;
  camera.Capture(cloud);
  const CameraIntrinsics k;
  DepthImage image;
  image.width = k.width;
  image.height = k.height;
  for (Eigen::Index i = 0; i < cloud.size(); ++i) {
    const float z = cloud.points(2, i);
    image.depth.push_back(std::isfinite(z) ? static_cast<std::uint16_t>(std::lround(z * 1000))
                                           : std::uint16_t{0});
  }
  WriteDepthPng(dir_ / "d.png", image);
  std::ofstream(dir_ / "k.json") << nlohmann::json{{"fx", k.fx},          {"fy", k.fy},
                                                   {"cx", k.cx},          {"cy", k.cy},
                                                   {"width", k.width},    {"height", k.height},
                                                   {"depth_scale", 0.001}}
                                        .dump();
  WritePointCloud(dir_ / "s.pcd", cloud);
  const std::string bundles = " --bundles " + (dir_ / "bundles").string();
  for (const std::string& input :
       {" --depth " + (dir_ / "d.png").string() + " --intrinsics " + (dir_ / "k.json").string(),
        " --cloud " + (dir_ / "s.pcd").string()}) {
    SCOPED_TRACE(input);
    const CliResult r = RunCli("detect" + bundles + input + " --json", dir_);
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["table"]["status"], "ok");
    ASSERT_EQ(j["table"]["normal"].size(), 3u);
    EXPECT_TRUE(j["table"]["offset"].is_number());
    ASSERT_EQ(j["clusters"].size(), 1u);
    const auto& c = j["clusters"][0];
    EXPECT_EQ(c["index"], 0);
    EXPECT_GT(c["points"].get<int>(), 500);
    const auto& d = c["detection"];
    ASSERT_FALSE(d.is_null()) << r.out;
    EXPECT_EQ(d["object"], "frustum") << r.out;
    EXPECT_GT(d["score"].get<double>(), 0.55);
    EXPECT_LT(d["tilt_deg"].get<double>(), 10.0);
    ASSERT_EQ(d["X_SO"]["matrix"].size(), 4u);
    ASSERT_EQ(d["X_SO"]["z_axis"].size(), 3u);
    const auto& t = d["X_SO"]["translation"];
    const Eigen::Vector3d X_CO = (scene.X_WC.inverse() * object.X_WO).translation();
    EXPECT_LT((Eigen::Vector3d(t[0], t[1], t[2]) - X_CO).norm(), 0.01) << r.out;
    for (const char* key : {"segmentation", "detection", "total"})
      EXPECT_GT(j["timing_ms"][key].get<double>(), 0.0) << key;
  }
  // The viewpoint mirrored through the table: no table is plausible.
  const CliResult flipped = RunCli(
      "detect" + bundles + " --cloud " + (dir_ / "s.pcd").string() + " --viewpoint 0,0,3", dir_);
  EXPECT_EQ(flipped.exit_code, 1) << flipped.out;
  EXPECT_NE(flipped.err.find("s.pcd: no table is plausible from the viewpoint"), std::string::npos)
      << flipped.err;
  // --depth without --intrinsics is a usage error.
  EXPECT_EQ(RunCli("detect" + bundles + " --depth " + (dir_ / "d.png").string(), dir_).exit_code,
            2);
}

TEST_F(DetectCli, ACloudWithoutAValidPointIsAnError) {
  PointCloud nan;
  nan.points.setConstant(3, 10, std::nanf(""));
  nan.width = 10;
  WritePointCloud(dir_ / "nan.pcd", nan);
  const CliResult r = RunCli(
      "detect --bundles " + (dir_ / "bundles").string() + " --cloud " + (dir_ / "nan.pcd").string(),
      dir_);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("nan.pcd: no valid point"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
}

// Exit codes of the front end, for the lean executable and for a command it
// hands to a helper: 0 success, 2 usage error.
TEST_F(DetectCli, UsageErrorsExitTwoInTheLeanExecutableAndInTheHelpers) {
  CliResult r = RunCli("--version", dir_);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("kgrasp"), std::string::npos) << r.out;
  r = RunCli("detect --no-such-flag", dir_);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  r = RunCli("no-such-command", dir_);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  r = RunCli("learn seds --no-such-flag", dir_);  // runs in kgrasp-learn
  EXPECT_EQ(r.exit_code, 2) << r.err;
  r = RunCli("bench --help", dir_);  // runs in kgrasp-bench
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("ppf"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace kg
