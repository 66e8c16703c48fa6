#include "runtime/ppf/ppf_matcher.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "learn/ppf/ppf_model_builder.h"
#include "tests/testing/ppf_test_shapes.h"

namespace kg {
namespace {

// The voting of Drost et al. written the slow way: every scene point is a
// reference, paired with every other point, each pair's key looked up and
// every entry's weight added to a fresh accumulator. Returns each
// reference's peak value (0 when nothing voted), the pairs whose key the
// model holds and the entries visited.
std::vector<std::uint32_t> BruteForcePeaks(const PpfModel& model, const SceneSurflets& scene, std::int64_t* hits,
                                           std::int64_t* matches) {
  const PpfQuantisation& q = model.quantisation();
  const std::uint32_t alpha_bins = static_cast<std::uint32_t>(q.num_alpha_bins);
  std::vector<std::uint32_t> peaks;
  *hits = 0;
  *matches = 0;
  for (int r = 0; r < scene.size(); ++r) {
    std::vector<std::uint32_t> acc(static_cast<std::size_t>(model.num_rows()) * alpha_bins, 0);
    const PpfReference ref = MakeReference(scene.point(r), scene.normal(r));
    for (int t = 0; t < scene.size(); ++t) {
      if (t == r) continue;
      const PpfPairFeature f = ComputePairFeature(ref, scene.point(t), scene.normal(t), q);
      const PpfHashTable::Range hit = model.table().Find(f.key);
      *hits += hit.empty() ? 0 : 1;
      *matches += static_cast<std::int64_t>(hit.size());
      for (const PpfEntry* e = hit.begin; e != hit.end; ++e) {
        const std::uint32_t diff = static_cast<std::uint16_t>(f.phi - e->phi);
        acc[e->row * alpha_bins + ((diff * alpha_bins) >> 16)] += e->weight;
      }
    }
    peaks.push_back(*std::max_element(acc.begin(), acc.end()));
  }
  return peaks;
}

// A view of the frustum with noisy normals plus a few far points (other
// grid cells, no pairs with the object).
SceneSurflets NoisyView(const TriangleMesh& mesh, unsigned seed) {
  const Pose X_SO =
      MakePose(AxisAngle(Eigen::Vector3d::UnitX(), -2.0), Eigen::Vector3d(0.02, -0.01, 0.6));
  const Surflets s = testing::VisibleSurflets(mesh, X_SO.inverse().translation(), X_SO, 400, seed);
  std::mt19937 rng(seed);
  std::normal_distribution<float> noise(0.0f, 0.1f);
  SceneSurflets out;
  for (Eigen::Index i = 0; i < s.size(); ++i) {
    const Eigen::Vector3f n =
        s.normals.col(i).cast<float>() + Eigen::Vector3f(noise(rng), noise(rng), noise(rng));
    out.push_back(s.points.col(i).cast<float>(), n.normalized());
  }
  for (int k = 0; k < 5; ++k)
    out.push_back(Eigen::Vector3f(0.5f + 0.1f * k, 0.3f, 1.2f), Eigen::Vector3f::UnitZ());
  return out;
}

// The fast voter (neighbour grid, batch features, compacted hash hits,
// banked accumulator) casts exactly the brute force's votes and finds the
// same peaks, for a pruned model (small accumulator, several banks) and a
// full one.
TEST(PpfMatcher, VotesEqualTheBruteForceVoter) {
  const TriangleMesh frustum = testing::MakeFrustum(0.03, 0.042, 0.10);
  PpfBuildOptions o;
  o.seed = 3;
  const PpfModel pruned = BuildPpfModel(frustum, Symmetry::kContinuousZ, "frustum", o).model;
  o.mode = PpfMode::kDrost;
  const PpfModel full = BuildPpfModel(frustum, Symmetry::kContinuousZ, "frustum", o).model;
  for (unsigned seed : {1u, 2u}) {
    const SceneSurflets scene = NoisyView(frustum, seed);
    for (const PpfModel* model : {&pruned, &full}) {
      PpfVoteOptions vo;
      vo.reference_fraction = 1.0;
      PpfVoteWorkspace ws;
      std::vector<PoseHypothesis> hyps;
      const PpfVoteStats stats = VotePoses(*model, scene, vo, ws, &hyps);
      std::int64_t hits = 0, matches = 0;
      std::vector<std::uint32_t> expected = BruteForcePeaks(*model, scene, &hits, &matches);
      expected.erase(std::remove(expected.begin(), expected.end(), 0u), expected.end());
      ASSERT_EQ(stats.reference_points, scene.size());
      EXPECT_EQ(stats.hits, hits) << ToString(model->mode()) << " seed " << seed;
      EXPECT_EQ(stats.matches, matches) << ToString(model->mode()) << " seed " << seed;
      EXPECT_GT(matches, 1000);
      std::vector<std::uint32_t> got;
      for (const PoseHypothesis& h : hyps) got.push_back(static_cast<std::uint32_t>(h.votes));
      std::sort(expected.begin(), expected.end());
      std::sort(got.begin(), got.end());
      EXPECT_EQ(got, expected) << ToString(model->mode()) << " seed " << seed;
    }
  }
}

}  // namespace
}  // namespace kg
