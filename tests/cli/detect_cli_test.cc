// `kgrasp detect` end to end: bundles with a ppf section, a PCD or PLY cloud
// in metres or millimetres, with or without a table.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "learn/ppf/ppf_model_builder.h"
#include "runtime/bundle/bundle_sections.h"
#include "runtime/bundle/bundle_writer.h"
#include "runtime/cloud_io/point_cloud_file.h"
#include "runtime/ppf/ppf_model_io.h"
#include "tests/testing/ppf_test_shapes.h"
#include "tests/testing/test_paths.h"

namespace kg {
namespace {

namespace fs = std::filesystem;

struct RunResult {
  int exit_code = -1;
  std::string out, err;
};

RunResult RunCli(const std::string& args, const fs::path& dir) {
  const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string cmd =
      std::string(KG_CLI) + " " + args + " > " + out.string() + " 2> " + err.string();
  const int status = std::system(cmd.c_str());
  RunResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  const auto slurp = [](const fs::path& p) {
    std::string s;
    if (FILE* f = std::fopen(p.c_str(), "r")) {
      char buf[4096];
      for (std::size_t n; (n = std::fread(buf, 1, sizeof(buf), f)) > 0;) s.append(buf, n);
      std::fclose(f);
    }
    return s;
  };
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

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
  const RunResult r = RunCli("detect --bundles " + (dir_ / "bundles").string() + " --cloud " +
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
  RunResult r = RunCli("detect --bundles " + (dir_ / "bundles").string() + " --cloud " +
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

// Exit codes of the front end, for the lean executable and for a command it
// hands to a helper: 0 success, 2 usage error.
TEST_F(DetectCli, UsageErrorsExitTwoInTheLeanExecutableAndInTheHelpers) {
  RunResult r = RunCli("--version", dir_);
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
