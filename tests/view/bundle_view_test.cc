// ViewBundle on a bundle made in the test: what it draws, and its errors.

#include "view/bundle_view.h"

#include <gtest/gtest.h>

#include "runtime/bundle/bundle_writer.h"
#include "runtime/common/error.h"
#include "tests/testing/test_paths.h"
#include "tests/view/view_test_data.h"

namespace kg::view {
namespace {

namespace fs = std::filesystem;

TEST(BundleViewTest, DrawsMeshPiecesBoxesGraspsAndAxis) {
  const fs::path dir = testing::FreshTempDir("bundle_view");
  testing::WriteFrustumBundle(dir / "frustum.h5");
  BundleViewOptions options;
  options.max_grasps = 20;
  const BundleView v = ViewBundle(dir / "frustum.h5", options);
  EXPECT_EQ(v.object, "frustum");
  EXPECT_GT(v.triangles, 100);
  EXPECT_EQ(v.pieces, 1);
  EXPECT_EQ(v.boxes, 1);
  EXPECT_EQ(v.grasps, 20);  // of 24, best first
  const std::string html = v.page.Html();
  for (const char* group :
       {"mesh (", "convex pieces (1)", "BADGr boxes (1)", "grasps (20 of 24)", "symmetry axis"})
    EXPECT_NE(html.find(group), std::string::npos) << group;
}

TEST(BundleViewTest, RejectsABundleWithNothingToDraw) {
  const fs::path dir = testing::FreshTempDir("bundle_view_empty");
  BundleMeta meta;
  meta.name = "empty";
  BundleWriter w(dir / "empty.h5", meta);
  w.Commit();
  try {
    ViewBundle(dir / "empty.h5");
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("empty.h5: nothing to draw"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(ViewBundle(dir / "missing.h5"), InputError);
  BundleViewOptions bad;
  bad.max_grasps = -1;
  EXPECT_THROW(ViewBundle(dir / "empty.h5", bad), ArgumentError);
}

}  // namespace
}  // namespace kg::view
