// The page ViewPage writes: self-contained (no network reference), its
// drawing readable back from the JSON it carries, text that cannot end the
// script early, arguments checked, and the size the issue asks for.

#include "view/view_page.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "runtime/common/error.h"
#include "tests/testing/ppf_test_shapes.h"
#include "view/viewer_script.h"

namespace kg::view {
namespace {

// The JSON between <script id="kg-data" ...> and </script>.
nlohmann::json PageData(const std::string& html) {
  const std::string open = "<script id=\"kg-data\" type=\"application/json\">";
  const std::size_t from = html.find(open);
  EXPECT_NE(from, std::string::npos);
  const std::size_t begin = from + open.size();
  return nlohmann::json::parse(html.substr(begin, html.find("</script>", begin) - begin));
}

std::vector<Grasp> SomeGrasps(int n) {
  std::vector<Grasp> grasps(n);
  for (int i = 0; i < n; ++i) {
    grasps[i].X_OG = Translation(Eigen::Vector3d(0.001 * i, 0, 0.05));
    grasps[i].width = 0.06;
    grasps[i].opening = 0.08;
    grasps[i].score = 1.0 - i / double(n);
  }
  return grasps;
}

TEST(ViewPageTest, ThePageHoldsTheScriptAndNoNetworkReference) {
  ViewPage page("mug");
  page.BeginGroup("mesh");
  page.AddMesh(testing::MakeFrustum(0.03, 0.04, 0.1), Pose::Identity(), {0.5, 0.5, 0.5});
  const std::string html = page.Html();
  EXPECT_NE(html.find(std::string(ViewerScript())), std::string::npos);
  EXPECT_GT(ViewerScript().size(), 100000u);  // three.js is in it
  EXPECT_FALSE(ThreeJsVersion().empty());
  // Nothing is fetched: no external script, style, image, font or module.
  for (const char* ref : {"src=", "href=", "url(", "@import", "https://", "import("})
    EXPECT_EQ(html.find(ref), std::string::npos) << ref;
  EXPECT_EQ(html.find("http://"), html.find("http://www.w3.org/1999/xhtml"))
      << "the only http:// is the XHTML namespace name three.js creates elements in";
}

TEST(ViewPageTest, TheDrawingIsInThePageAsJson) {
  ViewPage page("t");
  page.SetSubtitle("sub");
  page.AddInfo("k", "v");
  page.AddLabel(Eigen::Vector3d(1, 2, 3), "a label", {1, 0, 0});
  page.BeginGroup("second", false);
  page.AddArrow(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 2), 0.1, {0, 1, 0});
  page.AddGrasps(SomeGrasps(5), Pose::Identity(), Wsg50Geometry{}, 3);
  page.AddStage("perceive", 0.0, 0.5, true);
  EXPECT_EQ(page.item_count(), 3);
  const nlohmann::json j = PageData(page.Html());
  EXPECT_EQ(j["title"], "t");
  EXPECT_EQ(j["subtitle"], "sub");
  ASSERT_EQ(j["groups"].size(), 2u);
  EXPECT_EQ(j["groups"][0]["name"], "scene");  // the group Add* opens when none was begun
  EXPECT_EQ(j["groups"][0]["items"][0]["text"], "a label");
  EXPECT_EQ(j["groups"][0]["items"][0]["color"], "#ff0000");
  EXPECT_EQ(j["groups"][1]["visible"], false);
  const nlohmann::json& arrow = j["groups"][1]["items"][0];
  EXPECT_EQ(arrow["direction"], nlohmann::json({0.0, 0.0, 1.0}));
  const nlohmann::json& grasps = j["groups"][1]["items"][1];
  EXPECT_EQ(grasps["shown"], 3);
  EXPECT_EQ(grasps["scores"].get<std::string>().size(), 28u);  // 5 floats in base64
  EXPECT_EQ(j["timeline"][0]["name"], "perceive");
}

TEST(ViewPageTest, TextCannotCloseTheScriptEarly) {
  ViewPage page("</script><script>alert(1)</script>");
  page.AddLabel(Eigen::Vector3d::Zero(), "</script>", {0, 0, 0});
  const std::string html = page.Html();
  EXPECT_EQ(html.find("<script>alert"), std::string::npos);
  EXPECT_EQ(PageData(html)["groups"][0]["items"][0]["text"], "</script>");
}

TEST(ViewPageTest, RejectsBadArguments) {
  ViewPage page("t");
  EXPECT_THROW(page.AddPoints(Eigen::Matrix3Xf::Zero(3, 4), Eigen::Matrix3Xf::Zero(3, 3), {}, 0.01),
               ArgumentError);
  EXPECT_THROW(page.AddPoints(Eigen::Matrix3Xf::Zero(3, 4), Eigen::Matrix3Xf(3, 0), {}, 0.0),
               ArgumentError);
  EXPECT_THROW(page.AddStage("s", 1.0, 0.5, true), ArgumentError);
  EXPECT_THROW(page.AddArrow(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 1, {}),
               ArgumentError);
  TriangleMesh bad = testing::MakeFrustum(0.03, 0.04, 0.1);
  bad.faces(0, 0) = static_cast<int>(bad.num_vertices());
  EXPECT_THROW(page.AddMesh(bad, Pose::Identity(), {}), ArgumentError);
  EXPECT_EQ(page.item_count(), 0);
}

// The bound: a 16k-triangle mesh with 500 grasps stays under 3 MB.
TEST(ViewPageTest, A16kTriangleMeshWith500GraspsIsUnder3MB) {
  const TriangleMesh mesh = testing::MakeFrustum(0.03, 0.04, 0.1, 4000);
  ASSERT_GE(mesh.num_faces(), 16000);
  ViewPage page("big");
  page.AddMesh(mesh, Pose::Identity(), {0.5, 0.5, 0.5});
  page.AddGrasps(SomeGrasps(500), Pose::Identity(), Wsg50Geometry{}, 10);
  const std::size_t bytes = page.Html().size();
  EXPECT_LT(bytes, 3000000u);
  std::cout << "16k triangles (" << mesh.num_faces() << "), 500 grasps: " << bytes / 1e6 << " MB\n";
}

}  // namespace
}  // namespace kg::view
