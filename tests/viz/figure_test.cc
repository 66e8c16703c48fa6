#include "viz/figure.h"

#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "runtime/common/error.h"
#include "tests/testing/test_paths.h"

namespace kg::viz {
namespace {

TEST(FigureTest, WritesPngWithEveryPrimitive) {
  Figure fig(640, 320, 1, 2);
  fig.SetTitle("figure test");
  std::vector<double> x, y;
  for (int i = 0; i < 50; ++i) {
    x.push_back(i * 0.1);
    y.push_back(std::sin(i * 0.1));
  }
  Panel& a = fig.panel(0, 0);
  a.Line(x, y, Palette(0), 1.5, "sin");
  a.Scatter(x, y, Palette(1), 2.0);
  a.Arrows({0.0}, {0.0}, {1.0}, {0.5}, kBlack);
  a.Polygon({0, 1, 1}, {0, 0, 1}, Color{0, 0, 1, 0.2}, kBlack);
  a.Text(1, 0.5, "label");
  a.SetLabels("x", "y");
  Panel& b = fig.panel(0, 1);
  Eigen::MatrixXf img = Eigen::MatrixXf::Random(20, 30);
  img(3, 4) = NAN;
  b.Image(img, 0, 3, 0, 2, -1, 1);
  b.SetEqualAspect(true);
  const auto dir = testing::FreshTempDir("viz");
  const auto png = dir / "fig.png";
  fig.Save(png);
  std::ifstream in(png, std::ios::binary);
  char sig[8] = {};
  in.read(sig, 8);
  EXPECT_EQ(std::string(sig + 1, 3), "PNG");
  EXPECT_FALSE(std::filesystem::exists(dir / "fig.png.tmp"));
}

TEST(FigureTest, RejectsBadArguments) {
  EXPECT_THROW(Figure(0, 10), ArgumentError);
  Figure fig(100, 100);
  EXPECT_THROW(fig.panel(1, 0), ArgumentError);
  EXPECT_THROW(fig.panel().Line({1, 2}, {1}, kBlack), ArgumentError);
  EXPECT_THROW(fig.Save("/nonexistent_dir_kg/x.png"), InputError);
}

}  // namespace
}  // namespace kg::viz
