#include "learn/cds/cds_plot.h"

#include <gtest/gtest.h>

#include "learn/cds/cds_learner.h"
#include "learn/demos_io/demo_csv.h"
#include "tests/testing/test_paths.h"

namespace kg {
namespace {

TEST(CdsPlotTest, DrawsRolloutsFromTheDemoStarts) {
  DemoCsvOptions csv;
  csv.target_frame = TargetFrame::kNone;
  const DemoSet set = ReadDemoCsv(testing::SourceDir() / "demos" / "reach_demos.csv", csv);
  const CdsController controller(LearnCds(set.demos, CdsOptions()).model);
  EXPECT_EQ(
      CdsDemoRolloutFigure(controller, set.demos, "demos and rollouts").EncodePng().substr(1, 3),
      "PNG");
}

TEST(CdsPlotTest, DrawsRolloutsWithoutDemos) {
  Eigen::MatrixXd path(3, 3);
  path << 0.2, 0.1, 0.0, 0.1, 0.05, 0.0, -0.3, -0.1, 0.0;
  EXPECT_EQ(CdsReachFigure({}, {path}, "one rollout").EncodePng().substr(1, 3), "PNG");
}

}  // namespace
}  // namespace kg
