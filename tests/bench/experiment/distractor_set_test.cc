// Distractors of the mixed-scene experiment: the kitchenware variants a
// library has no model of, drawn distinct and reproducibly, with the
// geometry the camera and physics need; the summary and its picture.

#include "bench/experiment/distractor_set.h"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "bench/experiment/distractor_figure.h"
#include "models/kitchenware_variants.h"
#include "runtime/common/error.h"
#include "tests/testing/test_paths.h"

namespace kg {
namespace {

TEST(DistractorSetTest, AnEmptyLibraryKnowsNoVariant) {
  const ModelLibrary library;
  const DistractorSet set(library);
  ASSERT_EQ(set.size(), static_cast<int>(KitchenwareVariantNames().size()));
  for (const SceneObject& o : set.objects()) {
    EXPECT_GT(o.geometry.mesh.num_faces(), 100) << o.name;
    EXPECT_FALSE(o.geometry.convex_pieces.empty()) << o.name;
  }
}

TEST(DistractorSetTest, DrawsDistinctObjectsReproducibly) {
  const ModelLibrary library;
  const DistractorSet set(library);
  for (unsigned seed = 0; seed < 20; ++seed) {
    std::mt19937 a(seed), b(seed);
    const std::vector<SceneObject> first = set.Draw(3, a), again = set.Draw(3, b);
    ASSERT_EQ(first.size(), 3u);
    std::set<std::string> names;
    for (std::size_t i = 0; i < first.size(); ++i) {
      names.insert(first[i].name);
      EXPECT_EQ(first[i].name, again[i].name);
    }
    EXPECT_EQ(names.size(), 3u) << "seed " << seed;
  }
  std::mt19937 rng(1);
  EXPECT_EQ(set.Draw(set.size(), rng).size(), static_cast<std::size_t>(set.size()));
  EXPECT_THROW(set.Draw(set.size() + 1, rng), ArgumentError);
  EXPECT_THROW(set.Draw(-1, rng), ArgumentError);
}

// Two mixed-scene episodes as RunExperiment records them: one grasp of a
// distractor.
ExperimentSummary MixedSummary() {
  ExperimentSummary s;
  for (int k = 0; k < 2; ++k) {
    EpisodeRecord e;
    e.index = k;
    e.object = k ? "mug" : "soda_can";
    e.success = k == 0;
    e.cause = e.success ? FailureCause::kNone : FailureCause::kWrongDetection;
    e.distractors = {"jar", "flute"};
    e.distractors_named = k;
    e.grasped_distractor = k == 1;
    s.episodes.push_back(e);
    ++s.per_object[e.object].episodes;
    s.per_object[e.object].successes += e.success;
  }
  s.total = s.with_distractors = {2, 1};
  s.per_distractor["jar"] = {2, 1, 1};
  s.per_distractor["flute"] = {2, 0, 0};
  s.distractors_named = 1;
  s.distractor_grasps = 1;
  return s;
}

TEST(DistractorSetTest, TheSummaryCountsGraspsOfADistractor) {
  const ExperimentSummary s = MixedSummary();
  EXPECT_NE(s.Table().find("grasps of a distractor: 1"), std::string::npos) << s.Table();
  ExperimentOptions options;
  options.objects = {"soda_can", "mug"};
  options.distractors = 2;
  const nlohmann::json j = nlohmann::json::parse(s.ToJson(options));
  EXPECT_EQ(j["summary"]["distractors_per_episode"], 2);
  EXPECT_EQ(j["summary"]["distractor_grasps"], 1);
  EXPECT_EQ(j["summary"]["per_distractor"]["jar"]["grasped"], 1);
  EXPECT_EQ(j["episodes"][1]["grasped_distractor"], true);
  EXPECT_EQ(j["episodes"][0]["distractors"].size(), 2u);
}

TEST(DistractorSetTest, DrawsTheMixedSceneFigure) {
  const auto dir = testing::FreshTempDir("distractor_figure");
  const auto png = dir / "mixed.png";
  WriteDistractorFigure(MixedSummary(), png);
  std::ifstream in(png, std::ios::binary);
  char sig[8] = {};
  in.read(sig, 8);
  EXPECT_EQ(std::string(sig + 1, 3), "PNG");
  EXPECT_THROW(WriteDistractorFigure(ExperimentSummary(), dir / "none.png"), ArgumentError);
  EXPECT_FALSE(std::filesystem::exists(dir / "none.png"));
}

TEST(DistractorSetTest, NegativeDistractorsAreInvalid) {
  ExperimentOptions options;
  options.objects = {"mug"};
  options.distractors = -1;
  std::string why;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("distractors"), std::string::npos) << why;
}

}  // namespace
}  // namespace kg
