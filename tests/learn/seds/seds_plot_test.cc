#include "learn/seds/seds_plot.h"

#include <gtest/gtest.h>

#include <cmath>

#include "learn/seds/seds_learner.h"
#include "runtime/common/error.h"

namespace kg {
namespace {

// Demos of xdot = -x from four starts on the unit circle.
std::vector<Demo> LinearDemos() {
  std::vector<Demo> demos;
  for (int m = 0; m < 4; ++m) {
    const Eigen::Vector2d x0(std::cos(1.0 + 1.5 * m), std::sin(1.0 + 1.5 * m));
    Demo d;
    d.id = m;
    d.t = Eigen::VectorXd::LinSpaced(200, 0.0, 4.0);
    d.x.resize(2, 200);
    for (int i = 0; i < 200; ++i) d.x.col(i) = std::exp(-d.t(i)) * x0;
    d.xdot = -d.x;
    demos.push_back(d);
  }
  return demos;
}

TEST(SedsPlotTest, DrawsAModelFigure) {
  SedsOptions o;
  o.num_components = 1;
  const std::vector<Demo> demos = LinearDemos();
  const SedsResult r = LearnSeds(demos, Eigen::VectorXd::Zero(2), o);
  SedsPlotOptions po;
  po.title = "xdot = -x";
  EXPECT_EQ(SedsModelFigure(SedsDs(r.model), demos, po).EncodePng().substr(1, 3), "PNG");
  EXPECT_THROW(SedsModelFigure(SedsDs(r.model), {}, po), ArgumentError);
}

}  // namespace
}  // namespace kg
