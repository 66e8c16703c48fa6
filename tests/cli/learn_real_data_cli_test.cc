// The bad inputs of real recordings, end to end: each gives a non-zero exit,
// a message naming what is wrong, and no model file. A model failing its
// verification is written only with --allow-unverified, marked so, and the
// runtime refuses it. Also `demos clean`, `ds evaluate` and `ds rollout`, and
// CDS learning from base-frame recordings (--frame end).

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "runtime/common/file_bytes.h"
#include "tests/testing/cli_run.h"
#include "tests/testing/test_paths.h"

namespace kg {
namespace {

using testing::CliResult;
using testing::RunCli;

// Reach-like 3-D recordings in a base frame: `count` demos from scattered
// starts to scattered end points, moving last straight down (-z) onto the
// end point, at 100 Hz with velocity columns, resting at both ends. With
// `glitch`, a lasting 8 cm jump half-way that the velocities do not show (a
// recorder dropping samples).
void WriteReachDemos(const std::filesystem::path& file, int count, bool glitch,
                     double corrupt = 0) {
  std::ofstream out(file);
  out.precision(10);
  out << "demo,t,x,y,z,vx,vy,vz\n";
  for (int m = 0; m < count; ++m) {
    const Eigen::Vector3d end(0.5 + 0.03 * std::sin(m), -0.1 + 0.04 * std::cos(1.7 * m), 0.1);
    const Eigen::Vector3d start(0.2 + 0.05 * std::cos(2.3 * m), -0.5 + 0.06 * std::sin(m), 0.4);
    const Eigen::Vector3d above = end + Eigen::Vector3d(0, 0, 0.12);
    const double T = 2.5;
    const int N = 300;
    int skip = 0;
    for (int i = 0; i < N; ++i) {
      const double t = 0.01 * i;
      const double s = std::clamp((t - 0.2) / T, 0.0, 1.0);
      const double sm = s * s * s * (10 - 15 * s + 6 * s * s);  // minimum jerk
      const double dsm = (t > 0.2 && t < 0.2 + T) ? 30 * s * s * (1 - s) * (1 - s) / T : 0;
      Eigen::Vector3d p, v;
      if (sm < 0.7) {
        const double u = sm / 0.7;
        p = start + (above - start) * u + Eigen::Vector3d(0, 0.08, 0) * std::sin(M_PI * u);
        v = ((above - start) + Eigen::Vector3d(0, 0.08, 0) * M_PI * std::cos(M_PI * u)) * dsm / 0.7;
      } else {
        const double u = (sm - 0.7) / 0.3;
        p = above + (end - above) * u;
        v = (end - above) * dsm / 0.3;
      }
      if (glitch && i == 120) skip = 12;  // the next samples are lost, the clock keeps going
      const double tt = 0.01 * (i - (i >= 120 ? skip : 0));
      if (glitch && i >= 120 && i < 132) continue;
      if (corrupt != 0 && m == 1 && i == 150) p.x() = corrupt;
      out << m << "," << tt << "," << p.x() << "," << p.y() << "," << p.z() << "," << v.x() << ","
          << v.y() << "," << v.z() << "\n";
    }
  }
}

TEST(LearnRealDataCliTest, CleanReportsAndRepairsTheGlitchOfEveryDemo) {
  const auto dir = testing::FreshTempDir("learn_real_clean");
  WriteReachDemos(dir / "raw.csv", 4, true);
  const CliResult r = RunCli(
      "demos clean " + (dir / "raw.csv").string() + " -o " + (dir / "clean.csv").string(), dir);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  for (int m = 0; m < 4; ++m) {
    const std::string line = "demo " + std::to_string(m) + ":";
    const auto at = r.out.find(line);
    ASSERT_NE(at, std::string::npos) << r.out;
    const std::string row = r.out.substr(at, r.out.find('\n', at) - at);
    EXPECT_NE(row.find("jump at line"), std::string::npos) << row;
    EXPECT_NE(row.find("refilled"), std::string::npos) << row;
    EXPECT_NE(row.find("trimmed"), std::string::npos) << row;
  }
  EXPECT_NE(r.out.find("cleaned 4 demos: 4 glitches repaired"), std::string::npos) << r.out;
  EXPECT_TRUE(std::filesystem::exists(dir / "clean.csv"));
}

TEST(LearnRealDataCliTest, ACorruptValueFailsWithItsLineAndNoModel) {
  const auto dir = testing::FreshTempDir("learn_real_corrupt");
  WriteReachDemos(dir / "corrupt.csv", 4, false, 1e308);
  const auto model = dir / "m.h5";
  const CliResult r = RunCli(
      "learn seds --demos " + (dir / "corrupt.csv").string() + " -K 2 -o " + model.string(), dir);
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("corrupt.csv:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("corrupt value"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(model));
  const CliResult clean = RunCli(
      "demos clean " + (dir / "corrupt.csv").string() + " -o " + (dir / "out.csv").string(), dir);
  EXPECT_EQ(clean.exit_code, 1);
  EXPECT_FALSE(std::filesystem::exists(dir / "out.csv"));
}

TEST(LearnRealDataCliTest, ATargetTheDemosDoNotEndAtFailsWithNoModel) {
  const auto dir = testing::FreshTempDir("learn_real_target");
  WriteReachDemos(dir / "demos.csv", 4, false);
  const auto model = dir / "m.h5";
  const CliResult r = RunCli("learn seds --demos " + (dir / "demos.csv").string() +
                                 " -K 2 --target 0,0,0 -o " + model.string(),
                             dir);
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("from the target"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(model));
}

TEST(LearnRealDataCliTest, AnUnverifiedModelIsWrittenOnlyWhenAllowedAndTheRuntimeRefusesIt) {
  const auto dir = testing::FreshTempDir("learn_real_unverified");
  WriteReachDemos(dir / "demos.csv", 4, false);
  const auto model = dir / "m.h5";
  // Rollouts cannot reach the target in 0.05 s: check (d) fails.
  const std::string learn = "learn seds --demos " + (dir / "demos.csv").string() +
                            " -K 2 --max-time 0.05 -o " + model.string();
  const CliResult refused = RunCli(learn, dir);
  EXPECT_EQ(refused.exit_code, 1) << refused.out << refused.err;
  EXPECT_NE(refused.out.find("NOT VERIFIED"), std::string::npos) << refused.out;
  EXPECT_NE(refused.err.find("--allow-unverified"), std::string::npos) << refused.err;
  EXPECT_FALSE(std::filesystem::exists(model));
  const CliResult allowed = RunCli(learn + " --allow-unverified", dir);
  ASSERT_EQ(allowed.exit_code, 0) << allowed.out << allowed.err;
  EXPECT_NE(allowed.out.find("UNVERIFIED"), std::string::npos) << allowed.out;
  ASSERT_TRUE(std::filesystem::exists(model));
  const CliResult run = RunCli("ds rollout " + model.string() + " --from 0.2,-0.4,0.3", dir);
  EXPECT_EQ(run.exit_code, 1) << run.out << run.err;
  EXPECT_NE(run.err.find("refusing a model written unverified"), std::string::npos) << run.err;
  const CliResult verify = RunCli("learn verify " + model.string(), dir);
  EXPECT_EQ(verify.exit_code, 0) << verify.out;  // with the default time limit it passes
  EXPECT_NE(verify.out.find("marked UNVERIFIED"), std::string::npos) << verify.out;
}

TEST(LearnRealDataCliTest, LearnsEvaluatesAndRollsOutAModelOfRecordings) {
  const auto dir = testing::FreshTempDir("learn_real_evaluate");
  WriteReachDemos(dir / "train.csv", 5, true);
  WriteReachDemos(dir / "test.csv", 3, true);
  const auto model = dir / "m.h5";
  const CliResult learn = RunCli(
      "learn seds --demos " + (dir / "train.csv").string() + " --k-range 1:3 -o " + model.string(),
      dir);
  ASSERT_EQ(learn.exit_code, 0) << learn.out << learn.err;
  EXPECT_NE(learn.out.find("cross-validation"), std::string::npos) << learn.out;
  // By default K and the gating are chosen together, by the floor score.
  EXPECT_NE(learn.out.find("score floor"), std::string::npos) << learn.out;
  EXPECT_NE(learn.out.find("K=3 optimised"), std::string::npos) << learn.out;
  EXPECT_NE(learn.out.find("kernel-regression floor"), std::string::npos) << learn.out;
  const auto json = dir / "eval.json";
  const CliResult ev = RunCli(
      "ds evaluate " + model.string() + " --demos " + (dir / "test.csv").string() + " --train " +
          (dir / "train.csv").string() + " --max-time 120 --json " + json.string(),
      dir);
  ASSERT_EQ(ev.exit_code, 0) << ev.out << ev.err;
  const nlohmann::json j = nlohmann::json::parse(ReadFileBytes(json));
  for (const char* key : {"vrmse_mm_s", "baseline_vrmse_mm_s", "dtw_mm", "final_distance_mm",
                          "duration_ratio", "converged_fraction"}) {
    ASSERT_TRUE(j.contains(key)) << key;
  }
  // Globally stable: every rollout converges, given the time its slow final creep needs.
  EXPECT_EQ(j["converged_fraction"].get<double>(), 1.0);
  EXPECT_GT(j["baseline_vrmse_mm_s"].get<double>(), 0.0);
  EXPECT_LT(j["dtw_mm"].get<double>(), 30.0);  // the demos differ by up to ~10 cm
  EXPECT_TRUE(std::filesystem::exists(dir / "eval.png"));
  const CliResult roll = RunCli(
      "ds rollout " + model.string() + " --from -0.3,-0.4,0.3 --png " + (dir / "r.png").string(),
      dir);
  EXPECT_EQ(roll.exit_code, 0) << roll.out << roll.err;
  EXPECT_NE(roll.out.find("converged after"), std::string::npos) << roll.out;
  EXPECT_TRUE(std::filesystem::exists(dir / "r.png"));
}

TEST(LearnRealDataCliTest, EveryDemoOfALargeFileContributes) {
  const auto dir = testing::FreshTempDir("learn_real_large");
  WriteReachDemos(dir / "many.csv", 300, true);
  const auto model = dir / "m.h5";
  const CliResult r = RunCli(
      "learn seds --demos " + (dir / "many.csv").string() + " -K 3 -o " + model.string(), dir);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  // 20000 points in all: 66 from each of the 300 demos, not the first samples of a few.
  EXPECT_NE(r.out.find("19800 training points (300 demos, up to 66 each"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("peak memory"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("verdict: stable"), std::string::npos) << r.out;
  EXPECT_TRUE(std::filesystem::exists(model));
}

TEST(LearnRealDataCliTest, CdsFromBaseFrameRecordingsNeedsFrameEnd) {
  const auto dir = testing::FreshTempDir("learn_real_cds");
  WriteReachDemos(dir / "base.csv", 5, false);
  const auto model = dir / "cds.h5";
  const CliResult raw =
      RunCli("learn cds --demos " + (dir / "base.csv").string() + " -o " + model.string(), dir);
  EXPECT_EQ(raw.exit_code, 1) << raw.out << raw.err;
  EXPECT_NE(raw.err.find("--frame end"), std::string::npos) << raw.err;
  EXPECT_FALSE(std::filesystem::exists(model));
  const CliResult framed = RunCli("learn cds --demos " + (dir / "base.csv").string() +
                                      " --frame end --max-time 60 -o " + model.string(),
                                  dir);
  ASSERT_EQ(framed.exit_code, 0) << framed.out << framed.err;
  EXPECT_NE(framed.out.find("(e) PASS"), std::string::npos) << framed.out;
  EXPECT_NE(framed.out.find("worst approach angle"), std::string::npos) << framed.out;
  const CliResult verify = RunCli("learn verify " + model.string() + " --max-time 60", dir);
  EXPECT_EQ(verify.exit_code, 0) << verify.out << verify.err;
  EXPECT_NE(verify.out.find("coupled verification"), std::string::npos) << verify.out;
}

TEST(LearnRealDataCliTest, AnLpvDsModelIsLearnedVerifiedEvaluatedAndRolledOut) {
  const auto dir = testing::FreshTempDir("learn_real_lpv");
  WriteReachDemos(dir / "train.csv", 5, true);
  WriteReachDemos(dir / "test.csv", 3, true);
  const auto model = dir / "m.h5";
  const CliResult learn = RunCli("learn seds --demos " + (dir / "train.csv").string() +
                                     " --method lpv --k-range 1:3 -o " + model.string(),
                                 dir);
  ASSERT_EQ(learn.exit_code, 0) << learn.out << learn.err;
  EXPECT_NE(learn.out.find("LPV-DS: K = "), std::string::npos) << learn.out;
  EXPECT_NE(learn.out.find("kind lpvds"), std::string::npos) << learn.out;
  const CliResult verify = RunCli("learn verify " + model.string(), dir);
  EXPECT_EQ(verify.exit_code, 0) << verify.out << verify.err;
  const auto json = dir / "eval.json";
  const CliResult ev = RunCli(
      "ds evaluate " + model.string() + " --demos " + (dir / "test.csv").string() + " --train " +
          (dir / "train.csv").string() + " --max-time 120 --json " + json.string(),
      dir);
  ASSERT_EQ(ev.exit_code, 0) << ev.out << ev.err;
  const nlohmann::json j = nlohmann::json::parse(ReadFileBytes(json));
  EXPECT_EQ(j["kind"], "lpvds");
  EXPECT_EQ(j["converged_fraction"].get<double>(), 1.0);
  const CliResult roll = RunCli(
      "ds rollout " + model.string() + " --from -0.3,-0.4,0.3 --png " + (dir / "r.png").string(),
      dir);
  EXPECT_EQ(roll.exit_code, 0) << roll.out << roll.err;
  EXPECT_NE(roll.out.find("converged after"), std::string::npos) << roll.out;

  const auto bad = dir / "bad.h5";
  for (const char* flags :
       {"--method dmp", "--method lpv --clustering kmeans", "--method lpv --cv-score dtw",
        "--method lpv --lyapunov none", "--optimize-gating --fixed-gating", "--speed-weighting -1",
        "--floor-tolerance -0.1"}) {
    const CliResult r = RunCli(
        "learn seds --demos " + (dir / "train.csv").string() + " " + flags + " -o " + bad.string(),
        dir);
    EXPECT_EQ(r.exit_code, 2) << flags << "\n" << r.err;
    EXPECT_FALSE(std::filesystem::exists(bad)) << flags;
  }
}

TEST(LearnRealDataCliTest, ACdsWithLpvDsMasterAndSlaveIsVerifiedAsACoupledSystem) {
  const auto dir = testing::FreshTempDir("learn_real_cds_lpv");
  WriteReachDemos(dir / "base.csv", 5, false);
  const auto model = dir / "cds.h5";
  const CliResult r = RunCli("learn cds --demos " + (dir / "base.csv").string() +
                                 " --frame end --method lpv --max-time 60 -o " + model.string(),
                             dir);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("master (lpvds)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(e) PASS"), std::string::npos) << r.out;
  const CliResult verify = RunCli("learn verify " + model.string() + " --max-time 60", dir);
  EXPECT_EQ(verify.exit_code, 0) << verify.out << verify.err;
}

}  // namespace
}  // namespace kg
