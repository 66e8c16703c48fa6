#include "bench/experiment/experiment_figure.h"

#include <gtest/gtest.h>

#include <fstream>

#include "runtime/common/error.h"
#include "tests/testing/test_paths.h"

namespace kg {
namespace {

// A summary as RunExperiment fills it: two objects, one failure.
ExperimentSummary TwoObjectSummary() {
  ExperimentSummary s;
  for (int k = 0; k < 6; ++k) {
    EpisodeRecord e;
    e.index = k;
    e.object = k % 2 ? "plate" : "mug";
    e.success = k != 3;
    e.cause = e.success ? FailureCause::kNone : FailureCause::kSlip;
    e.perception_cpu_ms = 30.0 + k;
    s.episodes.push_back(e);
    SuccessCount& c = s.per_object[e.object];
    ++c.episodes;
    c.successes += e.success;
  }
  s.total = {6, 5};
  s.failure_causes = {{"slip", 1}, {"no cluster", 0}};
  s.perception_cpu_ms = SpreadOf({30, 31, 32, 33, 34, 35});
  s.perception_ms = s.segmentation_ms = s.detection_ms = s.selection_ms = s.perception_cpu_ms;
  return s;
}

TEST(ExperimentFigureTest, WritesAPng) {
  const auto png = testing::FreshTempDir("experiment_figure") / "experiment.png";
  WriteExperimentFigure(TwoObjectSummary(), png);
  std::ifstream in(png, std::ios::binary);
  char sig[8] = {};
  in.read(sig, 8);
  EXPECT_EQ(std::string(sig + 1, 3), "PNG");
  EXPECT_GT(std::filesystem::file_size(png), 10000u);
}

// With faults the picture has a third row (fault recovery, safety
// violations): taller than the four-panel one.
TEST(ExperimentFigureTest, FaultsAddARowOfPanels) {
  const auto dir = testing::FreshTempDir("experiment_figure_faults");
  ExperimentSummary s = TwoObjectSummary();
  WriteExperimentFigure(s, dir / "plain.png");
  FaultTally& t = s.faults["lift_slip"];
  t.episodes = t.fired = 3;
  t.recovered = 2;
  t.safe_ends = 1;
  t.failure_causes["slip"] = 1;
  s.safety_violations[static_cast<int>(SafetyInvariant::kTable)] = 1;
  s.safety_checks = 1000;
  WriteExperimentFigure(s, dir / "faults.png");
  auto height = [](const std::filesystem::path& png) {
    std::ifstream in(png, std::ios::binary);
    unsigned char h[24] = {};
    in.read(reinterpret_cast<char*>(h), 24);  // IHDR: height at bytes 20-23, big-endian
    return (h[20] << 24) | (h[21] << 16) | (h[22] << 8) | h[23];
  };
  EXPECT_EQ(height(dir / "plain.png"), 900);
  EXPECT_EQ(height(dir / "faults.png"), 1350);
}

TEST(ExperimentFigureTest, NoEpisodesIsAnError) {
  const auto png = testing::FreshTempDir("experiment_figure_empty") / "experiment.png";
  EXPECT_THROW(WriteExperimentFigure(ExperimentSummary(), png), ArgumentError);
  EXPECT_FALSE(std::filesystem::exists(png));
}

TEST(ExperimentFigureTest, AnUnwritablePathNamesTheFileAndLeavesNothing) {
  const auto png =
      testing::FreshTempDir("experiment_figure_bad") / "missing_dir" / "experiment.png";
  try {
    WriteExperimentFigure(TwoObjectSummary(), png);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(png.string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(png.parent_path()));
}

}  // namespace
}  // namespace kg
