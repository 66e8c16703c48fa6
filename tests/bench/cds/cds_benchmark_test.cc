#include "bench/cds/cds_benchmark.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "runtime/common/error.h"
#include "tests/testing/test_paths.h"

namespace kg {
namespace {

CdsBenchOptions TinyOptions() {
  CdsBenchOptions o;
  o.demos = testing::SourceDir() / "demos" / "reach_demos.csv";
  o.starts = 6;
  o.timing_steps = 100;
  o.shown_rollouts = 4;
  return o;
}

TEST(CdsBenchmarkTest, ATinyRunGivesSaneFigures) {
  std::vector<int> done;
  const CdsBenchResult r = RunCdsBenchmark(TinyOptions(), [&](int d, int total) {
    EXPECT_EQ(total, 6);
    done.push_back(d);
  });
  EXPECT_EQ(done, (std::vector<int>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(r.demos.size(), 8u);
  // Every start in the box converges, unpushed and pushed (the model is stable).
  EXPECT_EQ(r.converged, 6);
  EXPECT_EQ(r.pushed_converged, 6);
  EXPECT_DOUBLE_EQ(r.converged_fraction(), 1.0);
  EXPECT_LE(r.max_final_error_m, 1e-3);
  EXPECT_GE(r.max_approach_angle_deg, 0.0);
  EXPECT_LT(r.max_approach_angle_deg, 90.0);
  EXPECT_LT(r.pushed_max_approach_angle_deg, 90.0);
  EXPECT_LT(r.constraint_residual_m, 1e-6);
  EXPECT_TRUE(std::isfinite(r.learn_s) && r.learn_s > 0);
  EXPECT_TRUE(std::isfinite(r.step_us) && r.step_us > 0);
  ASSERT_EQ(r.shown.size(), 4u);
  for (const Eigen::MatrixXd& p : r.shown) {
    EXPECT_EQ(p.rows(), 3);
    EXPECT_GT(p.cols(), 1);
  }
}

TEST(CdsBenchmarkTest, JsonReportAndFigure) {
  const CdsBenchResult r = RunCdsBenchmark(TinyOptions());
  const nlohmann::json j = CdsBenchJson(r);
  for (const char* key :
       {"starts", "converged_fraction", "max_final_error_m", "max_approach_angle_deg",
        "perturbed_converged_fraction", "perturbed_max_approach_angle_deg", "step_us", "learn_s",
        "constraint_residual_m"}) {
    EXPECT_TRUE(j["summary"].contains(key)) << key;
  }
  EXPECT_EQ(j["summary"]["starts"], 6);
  const std::vector<std::string> lines = CdsBenchReport(r);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0].rfind("CDS bench on ", 0), 0u) << lines[0];
  EXPECT_EQ(lines[1].rfind("6 starts: converged 1.0000", 0), 0u) << lines[1];
  EXPECT_EQ(CdsBenchFigure(r).EncodePng().substr(1, 3), "PNG");
}

TEST(CdsBenchmarkTest, InvalidOptionsAreRejected) {
  for (auto change :
       {+[](CdsBenchOptions& o) { o.starts = 0; }, +[](CdsBenchOptions& o) { o.timing_steps = 0; },
        +[](CdsBenchOptions& o) { o.shown_rollouts = -1; }}) {
    CdsBenchOptions o = TinyOptions();
    change(o);
    std::string why;
    EXPECT_FALSE(o.IsValid(&why));
    EXPECT_FALSE(why.empty());
    EXPECT_THROW(RunCdsBenchmark(o), ArgumentError);
  }
}

TEST(CdsBenchmarkTest, AMissingDemosFileIsAnInputError) {
  CdsBenchOptions o = TinyOptions();
  o.demos = testing::SourceDir() / "demos" / "no_such_file.csv";
  EXPECT_THROW(RunCdsBenchmark(o), InputError);
}

}  // namespace
}  // namespace kg
