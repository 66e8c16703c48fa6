// ViewDetection on the simulated Xtion's view of a frustum on the table:
// the perception of `kgrasp detect`, drawn.

#include "view/detection_view.h"

#include <gtest/gtest.h>

#include "runtime/common/error.h"
#include "tests/testing/test_paths.h"
#include "tests/view/view_test_data.h"

namespace kg::view {
namespace {

namespace fs = std::filesystem;

TEST(DetectionViewTest, DrawsTheCloudTheTableAndTheDetectedModel) {
  const fs::path dir = testing::FreshTempDir("detection_view");
  fs::create_directory(dir / "bundles");
  testing::WriteFrustumBundle(dir / "bundles" / "frustum.h5");
  testing::WriteFrustumSceneCloud(dir / "scene.pcd");
  DetectionViewOptions options;
  options.max_points = 20000;
  const DetectionView v =
      ViewDetection(SensorSource{dir / "scene.pcd", {}, {}}, dir / "bundles", options);
  ASSERT_EQ(v.detection.table.status, TableTopStatus::kOk);
  ASSERT_EQ(v.detection.clusters.size(), 1u);
  EXPECT_TRUE(v.detection.clusters[0].interpretation.known);
  EXPECT_LE(v.points_drawn, 20000);
  EXPECT_GT(v.points_drawn, 10000);
  EXPECT_EQ(v.models, std::vector<std::string>{"frustum"});
  const std::string html = v.page.Html();
  for (const char* text : {"table plane", "detections", "frustum 0.", "1 known, 0 unknown"})
    EXPECT_NE(html.find(text), std::string::npos) << text;
}

TEST(DetectionViewTest, ErrorsNameTheFile) {
  const fs::path dir = testing::FreshTempDir("detection_view_errors");
  fs::create_directory(dir / "bundles");
  testing::WriteFrustumBundle(dir / "bundles" / "frustum.h5");
  try {
    ViewDetection(SensorSource{dir / "missing.pcd", {}, {}}, dir / "bundles");
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.pcd"), std::string::npos) << e.what();
  }
  DetectionViewOptions bad;
  bad.max_points = 0;
  EXPECT_THROW(ViewDetection(SensorSource{dir / "missing.pcd", {}, {}}, dir / "bundles", bad),
               ArgumentError);
}

}  // namespace
}  // namespace kg::view
