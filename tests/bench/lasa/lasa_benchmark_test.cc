#include "bench/lasa/lasa_benchmark.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "runtime/common/error.h"
#include "tests/testing/test_paths.h"

namespace kg {
namespace {

// Stability regression on the real benchmark: every LASA shape, learned with
// the benchmark's settings, must pass all four checks, and rollouts from all
// 7 demo starts must end within 0.1 dataset units of the target.
TEST(SedsLasaRegressionTest, EveryShapeLearnsAVerifiedModel) {
  const auto lasa = testing::LasaDirOrEmpty();
  if (lasa.empty()) {
    GTEST_SKIP() << "LASA data not found at " << (testing::SharedDir() / "data" / "lasa")
                 << " (its licence forbids shipping it); skipping the LASA regression";
  }
  LasaBenchmarkOptions o;
  o.data_dir = lasa;
  o.seds.num_components = 10;
  o.verification.grid_points = 10000;
  o.verification.random_points = 5000;
  o.compute_dtw = false;
  const LasaBenchmarkResult r = RunLasaBenchmark(o);
  ASSERT_EQ(r.shapes.size(), 30u);
  for (const auto& s : r.shapes) {
    EXPECT_TRUE(s.verified) << s.name << ":\n" << s.verification_text;
    EXPECT_EQ(s.starts_converged, 7) << s.name << ": worst end distance " << s.max_final_distance;
  }
  EXPECT_EQ(r.single_pattern.shapes, 26);
  // Accuracy guard (loose: the benchmark prints the real figures).
  EXPECT_LT(r.single_pattern.mean_rmse_test, 6.0);
  EXPECT_LT(r.single_pattern.mean_edot_test, 0.11);
}

// Two shapes (one single-pattern, one multi-model), quickly: the JSON, the
// report and the picture of the result.
LasaBenchmarkOptions TwoShapes(const std::filesystem::path& lasa) {
  LasaBenchmarkOptions o;
  o.data_dir = lasa;
  o.shapes = {"Angle", "Multi_Models_1"};
  o.seds.num_components = 2;
  o.verification.grid_points = 2000;
  o.verification.random_points = 1000;
  o.compute_dtw = false;
  o.threads = 1;
  return o;
}

TEST(LasaBenchmarkTest, JsonReportAndFigureOfATinyRun) {
  const auto lasa = testing::LasaDirOrEmpty();
  if (lasa.empty()) GTEST_SKIP() << "LASA data not found (its licence forbids shipping it)";
  std::vector<std::string> progressed;
  const LasaBenchmarkResult r =
      RunLasaBenchmark(TwoShapes(lasa), [&](int, int total, const std::string& name) {
        EXPECT_EQ(total, 2);
        progressed.push_back(name);
      });
  EXPECT_EQ(progressed, (std::vector<std::string>{"Angle", "Multi_Models_1"}));
  ASSERT_EQ(r.shapes.size(), 2u);
  EXPECT_EQ(r.single_pattern.shapes, 1);
  EXPECT_EQ(r.all.shapes, 2);
  EXPECT_EQ(r.options.threads, 1);
  EXPECT_TRUE(r.anchors.count("Angle")) << "anchors_seds.csv is read with the shapes";
  for (const LasaShapeResult& s : r.shapes) {
    EXPECT_EQ(s.num_components, 2);
    EXPECT_GE(s.starts_converged, 0);
    EXPECT_LE(s.starts_converged, 7);
    EXPECT_TRUE(std::isfinite(s.rmse_test) && s.rmse_test > 0) << s.name;
    EXPECT_GT(s.train_seconds, 0) << s.name;
  }
  EXPECT_GE(r.all.verified_fraction, 0.0);
  EXPECT_LE(r.all.verified_fraction, 1.0);
  EXPECT_GE(r.all.converged_fraction, 0.0);
  EXPECT_LE(r.all.converged_fraction, 1.0);

  const nlohmann::json j = LasaBenchJson(r);
  for (const char* key :
       {"shapes", "mean_rmse_train", "mean_rmse_test", "median_rmse_test", "mean_edot_test",
        "verified_fraction", "converged_fraction", "median_train_s", "max_train_s", "total_s",
        "all_shapes", "threads", "objective"}) {
    EXPECT_TRUE(j["summary"].contains(key)) << key;
  }
  EXPECT_EQ(j["summary"]["objective"], "mse");
  EXPECT_EQ(j["summary"]["all_shapes"]["shapes"], 2);
  ASSERT_EQ(j["shapes"].size(), 2u);
  EXPECT_EQ(j["shapes"][0]["name"], "Angle");
  EXPECT_TRUE(j["shapes"][0].contains("anchor"));
  EXPECT_FALSE(j["shapes"][1].contains("anchor"));
  for (const char* key :
       {"K", "rmse_train", "rmse_test", "edot_test", "train_s", "verified", "starts_converged"}) {
    EXPECT_TRUE(j["shapes"][0].contains(key)) << key;
  }

  const std::vector<std::string> lines = LasaBenchReport(r);
  ASSERT_GE(lines.size(), 10u);
  EXPECT_EQ(lines[0], "LASA benchmark: SEDS-mse, K 2, train demos 0-3, test 4-6, every 2nd sample");
  EXPECT_EQ(lines[2].rfind("Angle ", 0), 0u) << lines[2];
  EXPECT_EQ(lines[3].rfind("Multi_Models_1 ", 0), 0u) << lines[3];
  EXPECT_EQ(lines.back().rfind("All 2 shapes: ", 0), 0u) << lines.back();
  for (const std::string& line : lines) EXPECT_EQ(line.find('\n'), std::string::npos);
  EXPECT_EQ(LasaBenchFigure(r).EncodePng().substr(1, 3), "PNG");
}

TEST(LasaBenchmarkTest, TheReportNamesTheCrossValidationRange) {
  const auto lasa = testing::LasaDirOrEmpty();
  if (lasa.empty()) GTEST_SKIP() << "LASA data not found (its licence forbids shipping it)";
  LasaBenchmarkOptions o = TwoShapes(lasa);
  o.shapes = {"Angle"};
  o.seds.num_components = 0;
  o.seds.k_min = 2;
  o.seds.k_max = 3;
  o.seds.objective = SedsObjective::kLikelihood;
  const LasaBenchmarkResult r = RunLasaBenchmark(o);
  EXPECT_EQ(
      LasaBenchReport(r)[0],
      "LASA benchmark: SEDS-likelihood, K by cross-validation 2:3, train demos 0-3, test 4-6, "
      "every 2nd sample");
  EXPECT_EQ(LasaBenchJson(r)["summary"]["objective"], "likelihood");
}

TEST(LasaBenchmarkTest, InvalidOptionsAndAMissingFolderAreRejected) {
  LasaBenchmarkOptions o;
  o.data_dir = testing::FreshTempDir("lasa_missing") / "no_such_folder";
  EXPECT_THROW(RunLasaBenchmark(o), InputError);
  o.threads = 0;
  EXPECT_FALSE(o.IsValid(nullptr));
  EXPECT_THROW(RunLasaBenchmark(o), ArgumentError);
}

}  // namespace
}  // namespace kg
