#include "bench/lasa/lasa_benchmark.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace kg
