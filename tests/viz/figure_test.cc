#include "viz/figure.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace kg::viz {
namespace {

TEST(FigureTest, EncodesPngWithEveryPrimitive) {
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
  const std::string png = fig.EncodePng();
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_GT(png.size(), 2000u);  // more than an empty canvas's few hundred bytes
}

TEST(FigureTest, RejectsBadArguments) {
  EXPECT_THROW(Figure(0, 10), std::invalid_argument);
  Figure fig(100, 100);
  EXPECT_THROW(fig.panel(1, 0), std::invalid_argument);
  EXPECT_THROW(fig.panel().Line({1, 2}, {1}, kBlack), std::invalid_argument);
}

}  // namespace
}  // namespace kg::viz
