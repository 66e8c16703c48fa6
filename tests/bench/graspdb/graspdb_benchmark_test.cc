#include "bench/graspdb/graspdb_benchmark.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <tuple>
#include <vector>

#include "runtime/common/error.h"

namespace kg {
namespace {

GraspDbBenchOptions PlateTwice() {
  GraspDbBenchOptions o;
  o.objects = {"plate"};  // the quickest shipped object to build
  o.repeats = 2;
  return o;
}

TEST(GraspDbBenchmarkTest, ATinyRunGivesSaneFigures) {
  std::vector<std::tuple<std::string, int, int>> calls;
  const GraspDbBenchResult r =
      RunGraspDbBenchmark(PlateTwice(), [&](const std::string& object, int run, int repeats) {
        calls.emplace_back(object, run, repeats);
      });
  EXPECT_EQ(calls,
            (std::vector<std::tuple<std::string, int, int>>{{"plate", 1, 2}, {"plate", 2, 2}}));
  ASSERT_EQ(r.objects.size(), 1u);
  const GraspDbBenchEntry& e = r.objects[0];
  EXPECT_EQ(e.object, "plate");
  EXPECT_GT(e.summary.triangles, 0);
  EXPECT_GT(e.summary.hypotheses, 0);
  EXPECT_GT(e.summary.kept, 0);
  EXPECT_LE(e.summary.kept, e.summary.hypotheses);
  EXPECT_LE(e.summary.force_closure, e.summary.kept);
  EXPECT_GE(e.top_down_force_closure, 0);
  EXPECT_LE(e.top_down_force_closure, e.summary.force_closure);
  EXPECT_GE(e.best_score, 0.0);  // the plate's rim pinches score 0 (no force closure at mu = 0.5)
  EXPECT_LE(e.best_score, 1.0);
  EXPECT_GE(e.summary.force_closure_fraction(), 0.0);
  EXPECT_LE(e.summary.force_closure_fraction(), 1.0);
  EXPECT_TRUE(std::isfinite(e.summary.total_s) && e.summary.total_s > 0);
  EXPECT_TRUE(std::isfinite(e.summary.hypotheses_per_s()) && e.summary.hypotheses_per_s() > 0);
}

TEST(GraspDbBenchmarkTest, JsonReportAndFigure) {
  GraspDbBenchOptions o = PlateTwice();
  o.repeats = 1;
  const GraspDbBenchResult r = RunGraspDbBenchmark(o);
  const nlohmann::json j = GraspDbBenchJson(r);
  for (const char* key : {"benchmark", "repeats", "statistic", "options", "goals", "build_goal_met",
                          "checks_goal_met", "objects"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["benchmark"], "graspdb");
  EXPECT_EQ(j["build_goal_met"].get<bool>(), r.build_goal_met());
  ASSERT_EQ(j["objects"].size(), 1u);
  for (const char* key :
       {"object", "triangles", "build_s", "bvh_s", "check_s", "kept", "force_closure",
        "force_closure_fraction", "checks_per_s", "top_down_force_closure", "best_score"}) {
    EXPECT_TRUE(j["objects"][0].contains(key)) << key;
  }
  const std::vector<std::string> lines = GraspDbBenchReport(r);
  ASSERT_EQ(lines.size(), 3u);  // header, the plate, the goals
  EXPECT_EQ(lines[0].rfind("object ", 0), 0u) << lines[0];
  EXPECT_EQ(lines[1].rfind("plate ", 0), 0u) << lines[1];
  EXPECT_EQ(lines[2].rfind("goals: ", 0), 0u) << lines[2];
  EXPECT_EQ(GraspDbBenchFigure(r).EncodePng().substr(1, 3), "PNG");
}

TEST(GraspDbBenchmarkTest, InvalidOptionsAreRejectedBeforeAnyBuild) {
  int builds = 0;
  const auto count = [&](const std::string&, int, int) { ++builds; };
  GraspDbBenchOptions o = PlateTwice();
  o.repeats = 0;
  EXPECT_FALSE(o.IsValid(nullptr));
  EXPECT_THROW(RunGraspDbBenchmark(o, count), ArgumentError);
  o = PlateTwice();
  o.objects = {"plate", "spoon"};
  EXPECT_THROW(RunGraspDbBenchmark(o, count), ArgumentError);
  EXPECT_EQ(builds, 0);
}

}  // namespace
}  // namespace kg
