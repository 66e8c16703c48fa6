// The pages of `kgrasp view` in a real browser: Debian's chromium, headless,
// with software WebGL (SwiftShader) and every network request sent to a
// closed port, loads each kind of page and takes a screenshot. A page passes
// when it logged that it rendered, logged no error, and its 3-D view (the
// screenshot outside the panel, the footer and the time line) has a minimum
// share of pixels that are not the white background. Skipped, saying so,
// when chromium is not installed (scripts/install_deps.sh installs it).

#include <gtest/gtest.h>
#include <png.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "runtime/common/atomic_file.h"
#include "tests/testing/cli_run.h"
#include "tests/testing/ppf_test_shapes.h"
#include "tests/testing/test_paths.h"
#include "tests/view/view_test_data.h"
#include "view/episode_view.h"

namespace kg {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 900, kHeight = 700;

// chromium's path, or empty.
std::string Chromium() {
  for (const char* dir : {"/usr/bin", "/usr/local/bin", "/bin"}) {
    const fs::path p = fs::path(dir) / "chromium";
    if (fs::exists(p)) return p.string();
  }
  return "";
}

struct Screenshot {
  int exit_code = -1;
  std::string log;           // chromium's stderr: the page's console lines among it
  std::vector<uint8_t> rgb;  // (kHeight x kWidth x 3), empty when none was written
};

Screenshot TakeScreenshot(const fs::path& page, const fs::path& dir) {
  const fs::path png = dir / (page.stem().string() + ".png");
  const fs::path log = dir / (page.stem().string() + ".log");
  std::ostringstream cmd;
  cmd << "timeout 120 " << Chromium()
      << " --headless --no-sandbox --no-first-run --disable-extensions --disable-dev-shm-usage"
      << " --use-angle=swiftshader --enable-unsafe-swiftshader"
      << " --proxy-server=127.0.0.1:9 --proxy-bypass-list='<-loopback>'"
      << " --user-data-dir=" << (dir / (page.stem().string() + ".profile"))
      << " --window-size=" << kWidth << "," << kHeight << " --virtual-time-budget=4000"
      << " --enable-logging=stderr --v=0 --screenshot=" << png << " file://"
      << fs::absolute(page).string() << " > /dev/null 2> " << log;
  Screenshot s;
  const int status = std::system(cmd.str().c_str());
  s.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(log);
  s.log.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, png.c_str())) return s;
  image.format = PNG_FORMAT_RGB;
  std::vector<uint8_t> rgb(PNG_IMAGE_SIZE(image));
  if (image.width == kWidth && image.height == kHeight &&
      png_image_finish_read(&image, nullptr, rgb.data(), 0, nullptr)) {
    s.rgb = std::move(rgb);
  }
  png_image_free(&image);
  return s;
}

// Share of the 3-D view's pixels (right of the panel, between the footer and
// the time line) that differ from the white background.
double DrawnShare(const Screenshot& s) {
  int drawn = 0, all = 0;
  for (int y = 40; y < kHeight - 50; ++y) {
    for (int x = 380; x < kWidth; ++x) {
      const uint8_t* p = &s.rgb[3 * (y * kWidth + x)];
      drawn += (p[0] < 235 || p[1] < 235 || p[2] < 235) ? 1 : 0;
      ++all;
    }
  }
  return static_cast<double>(drawn) / all;
}

class ViewBrowser : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(testing::FreshTempDir("view_browser"));
    fs::create_directory(*dir_ / "bundles");
    testing::WriteFrustumBundle(*dir_ / "bundles" / "frustum.h5");
    testing::WriteFrustumSceneCloud(*dir_ / "scene.pcd");
  }
  void SetUp() override {
    if (Chromium().empty())
      GTEST_SKIP() << "chromium is not installed (scripts/install_deps.sh installs it): the "
                      "pages are not checked in a browser";
  }
  // Writes the page with `kgrasp view ARGS -o NAME.html`, loads it, checks it.
  void ExpectViewRendered(const std::string& args, const std::string& name, double min_share) {
    const fs::path page = *dir_ / (name + ".html");
    const testing::CliResult r = testing::RunCli("view " + args + " -o " + page.string(), *dir_);
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
    ExpectRendered(page, min_share);
  }
  void ExpectRendered(const fs::path& page, double min_share) {
    const std::string name = page.stem().string();
    const Screenshot s = TakeScreenshot(page, *dir_);
    EXPECT_EQ(s.exit_code, 0) << s.log;
    EXPECT_NE(s.log.find("kgrasp-view: rendered"), std::string::npos) << s.log;
    EXPECT_EQ(s.log.find("kgrasp-view: error"), std::string::npos) << s.log;
    EXPECT_EQ(s.log.find("Uncaught"), std::string::npos) << s.log;
    ASSERT_FALSE(s.rgb.empty()) << "no " << kWidth << "x" << kHeight << " screenshot\n" << s.log;
    const double share = DrawnShare(s);
    EXPECT_GT(share, min_share) << name << ": only " << 100 * share << "% of the view drawn";
    std::cout << name << ".html: " << fs::file_size(page) / 1e6 << " MB, " << 100 * share
              << "% of the view drawn\n";
  }
  static fs::path* dir_;
};
fs::path* ViewBrowser::dir_ = nullptr;

TEST_F(ViewBrowser, RendersABundlePage) {
  ExpectViewRendered((*dir_ / "bundles" / "frustum.h5").string(), "bundle", 0.05);
}

TEST_F(ViewBrowser, RendersACloudWithItsDetections) {
  ExpectViewRendered(
      "--cloud " + (*dir_ / "scene.pcd").string() + " --bundles " + (*dir_ / "bundles").string(),
      "scene", 0.05);
}

// An episode as `kgrasp run --html` draws it: a frustum on the table, a
// tool path curving down to it against a straight reference, the grasp and
// the stages (made here: running a real episode needs full bundles).
TEST_F(ViewBrowser, RendersAnEpisodePage) {
  Scene scene;
  SceneObject object;
  object.name = "frustum";
  object.geometry.mesh = testing::MakeFrustum(0.03, 0.042, 0.10);
  object.X_WO = Translation(Eigen::Vector3d(0.6, 0.0, scene.table.height));
  scene.objects.push_back(object);
  SimEpisodeResult r;
  r.success = true;
  r.detail = "lifted";
  const Eigen::Vector3d start(0.3, 0.2, 1.2), goal(0.6, 0.0, scene.table.height + 0.05);
  for (int i = 0; i <= 50; ++i) {
    TrajectorySample s;
    s.t = 0.05 * i;
    const double a = i / 50.0;
    s.p_WT_ref = start + a * (goal - start);
    s.p_WT = s.p_WT_ref + Eigen::Vector3d(0, 0.05 * std::sin(M_PI * a), 0);
    r.pipeline.trajectory.push_back(s);
  }
  SelectedGrasp g;
  g.q_pregrasp.setZero();
  g.q_grasp.setZero();
  g.q_lift.setZero();
  g.X_WG = MakePose(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix(), goal);
  g.X_WP = g.X_WG * Translation(Eigen::Vector3d(0, 0, -0.1));
  g.X_WL = Translation(Eigen::Vector3d(0, 0, 0.1)) * g.X_WG;
  g.standoff = 0.1;
  g.grasp.width = 0.07;
  g.grasp.score = 0.9;
  r.pipeline.grasp = g;
  for (const EpisodeState state : {EpisodeState::kPerceive, EpisodeState::kReach})
    r.pipeline.stages.push_back(
        {state, 120.0, state == EpisodeState::kReach ? 2.5 : 0.0, "", false});
  const fs::path page = *dir_ / "episode.html";
  WriteFileAtomically(page, view::ViewEpisode(scene, ModelLibrary(), r, "episode").Html());
  ExpectRendered(page, 0.05);
}

// The commands on the shipped mug: `kgrasp bundle build`, then
// `kgrasp view mug.h5` and `kgrasp run --random --seed 1 --html` (about 20 s
// of building and simulating before the browser).
TEST_F(ViewBrowser, RendersTheMugBundleAndItsEpisodeFromTheCli) {
  const fs::path bundles = *dir_ / "mug_bundles";
  fs::create_directory(bundles);
  const std::string mug = (bundles / "mug.h5").string();
  testing::CliResult r =
      testing::RunCli("bundle build --object mug --demos " +
                          (testing::SourceDir() / "demos").string() + " -o " + mug,
                      *dir_);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  ExpectViewRendered(mug, "mug", 0.05);
  const fs::path episode = *dir_ / "mug_episode.html";
  r = testing::RunCli("run --random --seed 1 --objects mug --bundles " + bundles.string() +
                          " --html " + episode.string(),
                      *dir_);
  ASSERT_TRUE(fs::exists(episode)) << r.out << r.err;
  ExpectRendered(episode, 0.05);
}

}  // namespace
}  // namespace kg
