// Detection-only bundles from point clouds: a synthetic partial view without
// normals builds a bundle with only /ppf that the grasping runtime refuses by
// name; a wrong unit is an error naming the unit that fits; and on the real
// Kinect data (skipped when ../shared is absent) the milk carton built from
// its model view is found in the clutter scene within the reference pose's
// tolerance (ADD < 0.1 x the model's diameter).

#include "learn/bundle_compiler/cloud_bundle_compiler.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "models/kitchenware.h"
#include "runtime/bundle/bundle_reader.h"
#include "runtime/bundle/bundle_sections.h"
#include "runtime/common/error.h"
#include "runtime/perception/cloud_detection.h"
#include "runtime/perception/ppf_model_folder.h"
#include "runtime/pipeline/object_model.h"
#include "tests/testing/test_paths.h"

namespace kg {
namespace {

namespace fs = std::filesystem;

// The half of a mug's surface that faces a camera at +x, 0.5 m away; no normals.
PointCloud MugView() {
  const TriangleMesh mesh = MakeKitchenObject("mug").mesh;
  std::mt19937 rng(5);
  const Surflets s = SampleSurface(mesh, 20000, rng);
  PointCloud cloud;
  std::vector<Eigen::Vector3f> kept;
  for (Eigen::Index i = 0; i < s.size(); ++i)
    if (s.normals(0, i) > 0.2) kept.push_back(s.points.col(i).cast<float>());
  cloud.points.resize(3, static_cast<Eigen::Index>(kept.size()));
  for (size_t k = 0; k < kept.size(); ++k) cloud.points.col(static_cast<Eigen::Index>(k)) = kept[k];
  cloud.width = static_cast<int>(kept.size());
  return cloud;
}

TEST(CloudBundle, APartialViewBuildsADetectionOnlyBundle) {
  const fs::path dir = testing::FreshTempDir("cloud_bundle");
  CloudWriteOptions w;
  w.X_WS = Translation(Eigen::Vector3d(0.5, 0.0, 0.05));  // the sensor, for the normals' sign
  WritePointCloud(dir / "mug_view.pcd", MugView(), w);
  const CloudBundleSummary s = CompileCloudBundle(dir / "mug_view.pcd", {}, dir / "mug_view.h5");
  EXPECT_EQ(s.name, "mug_view");
  EXPECT_TRUE(s.normals_estimated);
  EXPECT_GT(s.points_used, 0.9 * s.points_read);
  EXPECT_GT(s.ppf.surflets, 20);
  const BundleReader reader(dir / "mug_view.h5");
  EXPECT_TRUE(reader.HasSection(kPpfSection));
  EXPECT_FALSE(reader.HasSection(kGraspSection));
  EXPECT_NE(reader.meta().build_params.find("\"detection_only\":true"), std::string::npos);
  try {
    LoadObjectModel(dir / "mug_view.h5");
    ADD_FAILURE() << "expected kg::InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("detection-only"), std::string::npos) << e.what();
  }
  const PpfModelFolder folder = LoadPpfModelFolder(dir);
  ASSERT_EQ(folder.models.size(), 1u);
  EXPECT_EQ(folder.detection_only, std::vector<std::string>{"mug_view"});
}

TEST(CloudBundle, AWrongUnitIsAnErrorNamingTheUnitThatFits) {
  const fs::path dir = testing::FreshTempDir("cloud_bundle_units");
  CloudWriteOptions w;
  w.unit = LengthUnit::kMillimetres;
  WritePointCloud(dir / "mug_mm.ply", MugView(), w);
  try {
    CompileCloudBundle(dir / "mug_mm.ply", {}, dir / "mug.h5");
    ADD_FAILURE() << "expected kg::InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("mug_mm.ply"), std::string::npos) << what;
    EXPECT_NE(what.find("--units mm"), std::string::npos) << what;
  }
  EXPECT_FALSE(fs::exists(dir / "mug.h5"));
  CloudBundleOptions mm;
  mm.unit = LengthUnit::kMillimetres;
  EXPECT_NO_THROW(CompileCloudBundle(dir / "mug_mm.ply", mm, dir / "mug.h5"));
}

// The 4x4 of milk_reference_pose.txt (lines after the # comments).
Pose ReadReferencePose(const fs::path& path) {
  std::ifstream in(path);
  Eigen::Matrix4d M;
  int n = 0;
  for (std::string line; std::getline(in, line) && n < 16;) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    for (double v; words >> v && n < 16; ++n) M(n / 4, n % 4) = v;
  }
  EXPECT_EQ(n, 16) << path;
  Pose X = Pose::Identity();
  X.matrix() = M;
  return X;
}

TEST(CloudBundle, TheRealMilkCartonIsFoundInTheKinectScene) {
  const fs::path clouds = testing::SharedDir() / "data" / "real" / "clouds";
  if (!fs::exists(clouds / "milk_model_view.pcd"))
    GTEST_SKIP() << "real clouds not found at " << clouds;
  const fs::path dir = testing::FreshTempDir("cloud_bundle_milk");
  CloudBundleOptions o;
  o.name = "milk";
  const CloudBundleSummary s =
      CompileCloudBundle(clouds / "milk_model_view.pcd", o, dir / "milk.h5");
  const PpfModelFolder folder = LoadPpfModelFolder(dir);
  const CloudDetection r = DetectCloud(
      folder.models, SegmentCloud(ReadPointCloud(clouds / "milk_cartoon_all_small_clorox.pcd")));
  // The best-scoring detection over the clusters.
  const Detection* best = nullptr;
  for (const ClusterDetection& c : r.clusters)
    for (const Detection& d : c.result.detections)
      if (best == nullptr || d.score > best->score) best = &d;
  ASSERT_NE(best, nullptr);
  const Pose X_ref = ReadReferencePose(clouds / "milk_reference_pose.txt");
  const PointCloud model = ReadPointCloud(clouds / "milk_model_view.pcd");
  double add = 0;
  Eigen::Index n = 0;
  for (Eigen::Index i = 0; i < model.size(); ++i) {
    if (!model.valid(i)) continue;
    const Eigen::Vector3d p = model.points.col(i).cast<double>();
    add += (best->X_SO * p - X_ref * p).norm();
    ++n;
  }
  add /= static_cast<double>(n);
  RecordProperty("add_mm", std::to_string(1e3 * add));
  RecordProperty("diameter_mm", std::to_string(1e3 * s.diameter));
  EXPECT_LT(add, 0.1 * s.diameter) << "ADD " << add << " m, diameter " << s.diameter << " m";
}

}  // namespace
}  // namespace kg
