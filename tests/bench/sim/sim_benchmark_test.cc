#include "bench/sim/sim_benchmark.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "runtime/common/error.h"

namespace kg {
namespace {

SimBenchOptions TinyOptions() {
  SimBenchOptions o;
  o.ik_poses = 6;
  o.camera_frames = 2;
  o.physics_seconds = 0.05;
  o.kinematics_repetitions = 20;
  return o;
}

bool FinitePositive(double v) { return std::isfinite(v) && v > 0; }

// One tiny run shared by the tests (the grasp trial alone simulates
// seconds), with the parts its progress reported.
struct TinyRun {
  std::vector<std::string> parts;
  SimBenchResult result;
};

const TinyRun& Tiny() {
  static const TinyRun run = [] {
    TinyRun t;
    t.result =
        RunSimBenchmark(TinyOptions(), [&](const std::string& part) { t.parts.push_back(part); });
    return t;
  }();
  return run;
}

TEST(SimBenchmarkTest, ReportsEachPartInOrder) {
  EXPECT_EQ(Tiny().parts, (std::vector<std::string>{"physics", "camera", "kinematics"}));
}

TEST(SimBenchmarkTest, ATinyRunGivesSaneFigures) {
  const SimBenchResult& r = Tiny().result;
  EXPECT_TRUE(FinitePositive(r.physics_timestep_s));
  EXPECT_TRUE(FinitePositive(r.realtime_factor_idle));
  EXPECT_TRUE(FinitePositive(r.realtime_factor_motion));
  EXPECT_TRUE(FinitePositive(r.realtime_factor_trial));
  EXPECT_TRUE(FinitePositive(r.steps_per_second_idle));
  EXPECT_LE(r.realtime_factor(), r.realtime_factor_idle);
  // The bench's side grasp of the cup lifts it, without MuJoCo warnings.
  EXPECT_EQ(r.grasp_trial_outcome, "lifted");
  EXPECT_GT(r.grasp_trial_object_rise_m, 0.05);
  EXPECT_EQ(r.grasp_trial_warnings, 0);
  EXPECT_EQ(r.camera_width, 640);
  EXPECT_EQ(r.camera_height, 480);
  EXPECT_GT(r.camera_valid_points, 0);
  EXPECT_LE(r.camera_valid_points, 640 * 480);
  ASSERT_EQ(r.camera_frame_ms.size(), 2u);
  for (double ms : r.camera_frame_ms) EXPECT_TRUE(FinitePositive(ms));
  ASSERT_EQ(r.ik_ms.size(), 6u);
  ASSERT_EQ(r.kdl_lma_ms.size(), 6u);
  EXPECT_GE(r.ik_successes, 0);
  EXPECT_LE(r.ik_successes, 6);
  EXPECT_LE(r.kdl_lma_successes, 6);
  EXPECT_LE(r.kdl_lma_limit_violations, r.kdl_lma_successes);
  // Our solver keeps to the limits and meets the pose when it succeeds.
  EXPECT_EQ(r.ik_limit_violations, 0);
  EXPECT_LT(r.ik_max_position_error_m, 1e-3);
  EXPECT_LT(r.ik_max_orientation_error_rad, 1e-2);
  EXPECT_TRUE(FinitePositive(r.fk_us));
  EXPECT_TRUE(FinitePositive(r.jacobian_us));
}

TEST(SimBenchmarkTest, JsonReportAndFigure) {
  const SimBenchResult& r = Tiny().result;
  const nlohmann::json j = SimBenchJson(r);
  for (const char* key : {"physics_timestep_s",
                          "physics_realtime_factor",
                          "physics_realtime_factor_idle",
                          "physics_realtime_factor_arm_motion",
                          "physics_realtime_factor_grasp_trial",
                          "physics_steps_per_second_idle",
                          "grasp_trial_outcome",
                          "grasp_trial_object_rise_m",
                          "camera_valid_points",
                          "camera_frame_ms",
                          "camera_frame_ms_median",
                          "camera_width",
                          "camera_height",
                          "ik_poses",
                          "ik_solve_ms_mean",
                          "ik_solve_ms_median",
                          "ik_solve_ms_p95",
                          "ik_success_rate",
                          "ik_max_position_error_m",
                          "ik_max_orientation_error_deg",
                          "ik_limit_violations",
                          "kdl_lma_solve_ms_mean",
                          "kdl_lma_success_rate",
                          "kdl_lma_limit_violation_rate",
                          "ik_time_ratio_vs_kdl_lma",
                          "fk_us",
                          "jacobian_us"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  for (const char* rate :
       {"ik_success_rate", "kdl_lma_success_rate", "kdl_lma_limit_violation_rate"}) {
    EXPECT_GE(j[rate].get<double>(), 0.0) << rate;
    EXPECT_LE(j[rate].get<double>(), 1.0) << rate;
  }
  EXPECT_LE(j["ik_solve_ms_median"].get<double>(), j["ik_solve_ms_p95"].get<double>());
  const std::vector<std::string> lines = SimBenchReport(r);
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[0].rfind("physics (dt ", 0), 0u) << lines[0];
  EXPECT_EQ(lines[1].rfind("camera 640x480: ", 0), 0u) << lines[1];
  EXPECT_EQ(lines[4].rfind("FK ", 0), 0u) << lines[4];
  EXPECT_EQ(SimBenchFigure(r).EncodePng().substr(1, 3), "PNG");
}

TEST(SimBenchmarkTest, InvalidOptionsAreRejected) {
  for (auto change : {+[](SimBenchOptions& o) { o.ik_poses = 0; },
                      +[](SimBenchOptions& o) { o.camera_frames = 0; },
                      +[](SimBenchOptions& o) { o.physics_seconds = 0; },
                      +[](SimBenchOptions& o) { o.physics_seconds = NAN; },
                      +[](SimBenchOptions& o) { o.kinematics_repetitions = 0; }}) {
    SimBenchOptions o = TinyOptions();
    change(o);
    std::string why;
    EXPECT_FALSE(o.IsValid(&why));
    EXPECT_FALSE(why.empty());
    EXPECT_THROW(RunSimBenchmark(o), ArgumentError);
  }
}

}  // namespace
}  // namespace kg
