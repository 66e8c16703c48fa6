#include "runtime/ppf/ppf_matcher.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>
#include <vector>

#include "learn/ppf/ppf_model_builder.h"
#include "runtime/ppf/simd/ppf_vote_kernels.h"
#include "tests/testing/ppf_simd_levels.h"
#include "tests/testing/ppf_test_shapes.h"

namespace kg {
namespace {

// The voting of Drost et al. written the slow way for reference point r:
// paired with every other point, each pair's key looked up and every
// entry's weight added to a fresh accumulator (rows x alpha bins), which is
// returned; adds the pairs whose key the model holds to *hits and the
// entries visited to *matches. With a spread margin the neighbouring keys
// vote too.
std::vector<std::uint32_t> BruteForceAccumulator(const PpfModel& model, const SceneSurflets& scene,
                                                 int r, std::int64_t* hits, std::int64_t* matches,
                                                 float spread_margin = 0.0f) {
  const PpfQuantisation& q = model.quantisation();
  const std::uint32_t alpha_bins = static_cast<std::uint32_t>(q.num_alpha_bins);
  std::vector<std::uint32_t> acc(static_cast<std::size_t>(model.num_rows()) * alpha_bins, 0);
  const PpfReference ref = MakeReference(scene.point(r), scene.normal(r));
  for (int t = 0; t < scene.size(); ++t) {
    if (t == r) continue;
    const PpfPairFeature f =
        ComputePairFeature(ref, scene.point(t), scene.normal(t), q, spread_margin);
    for (std::uint32_t key : {f.key, f.neighbour_key}) {
      const PpfHashTable::Range hit = model.table().Find(key);
      *hits += hit.empty() ? 0 : 1;
      *matches += static_cast<std::int64_t>(hit.size());
      for (const PpfEntry* e = hit.begin; e != hit.end; ++e) {
        const std::uint32_t diff = static_cast<std::uint16_t>(f.phi - e->phi);
        acc[e->row * alpha_bins + ((diff * alpha_bins) >> 16)] += e->weight;
      }
    }
  }
  return acc;
}

// Every scene point a reference: each one's peak value (0 when nothing
// voted), the pairs whose key the model holds and the entries visited.
std::vector<std::uint32_t> BruteForcePeaks(const PpfModel& model, const SceneSurflets& scene,
                                           std::int64_t* hits, std::int64_t* matches) {
  std::vector<std::uint32_t> peaks;
  *hits = 0;
  *matches = 0;
  for (int r = 0; r < scene.size(); ++r) {
    const std::vector<std::uint32_t> acc = BruteForceAccumulator(model, scene, r, hits, matches);
    peaks.push_back(*std::max_element(acc.begin(), acc.end()));
  }
  return peaks;
}

// The accumulator smoothed over alpha by (1, 2, 1), circular.
std::vector<std::uint32_t> SmoothedOverAlpha(const std::vector<std::uint32_t>& acc,
                                             int alpha_bins) {
  std::vector<std::uint32_t> out(acc.size());
  for (std::size_t row = 0; row < acc.size() / alpha_bins; ++row) {
    for (int b = 0; b < alpha_bins; ++b) {
      const std::size_t at = row * alpha_bins;
      out[at + b] = acc[at + (b + alpha_bins - 1) % alpha_bins] + 2 * acc[at + b] +
                    acc[at + (b + 1) % alpha_bins];
    }
  }
  return out;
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

// A pruned model (small accumulator, several banks) and a full one.
class PpfMatcherAtLevel : public testing::PpfSimdLevelTest<> {
 protected:
  static void SetUpTestSuite() {
    const TriangleMesh frustum = testing::MakeFrustum(0.03, 0.042, 0.10);
    PpfBuildOptions o;
    o.seed = 3;
    pruned_ = new PpfModel(BuildPpfModel(frustum, Symmetry::kContinuousZ, "frustum", o).model);
    o.mode = PpfMode::kDrost;
    full_ = new PpfModel(BuildPpfModel(frustum, Symmetry::kContinuousZ, "frustum", o).model);
    scenes_ = new std::vector<SceneSurflets>{NoisyView(frustum, 1), NoisyView(frustum, 2)};
  }
  static void TearDownTestSuite() {
    delete pruned_;
    delete full_;
    delete scenes_;
  }
  static PpfModel* pruned_;
  static PpfModel* full_;
  static std::vector<SceneSurflets>* scenes_;  // noisy views, seeds 1 and 2
};
PpfModel* PpfMatcherAtLevel::pruned_ = nullptr;
PpfModel* PpfMatcherAtLevel::full_ = nullptr;
std::vector<SceneSurflets>* PpfMatcherAtLevel::scenes_ = nullptr;

// At every level the fast voter (neighbour grid, batch features, compacted
// hash hits, banked accumulator) casts exactly the brute force's votes and
// finds the same peaks.
TEST_P(PpfMatcherAtLevel, VotesEqualTheBruteForceVoter) {
  for (std::size_t seed = 0; seed < scenes_->size(); ++seed) {
    const SceneSurflets& scene = (*scenes_)[seed];
    for (const PpfModel* model : {pruned_, full_}) {
      SCOPED_TRACE(::testing::Message() << ToString(model->mode()) << " scene " << seed);
      PpfVoteOptions vo;
      vo.reference_fraction = 1.0;
      vo.max_references = 0;  // the fraction, however large the scene
      vo.simd = GetParam();
      PpfVoteWorkspace ws;
      std::vector<PoseHypothesis> hyps;
      const PpfVoteStats stats = VotePoses(*model, scene, vo, ws, &hyps);
      std::int64_t hits = 0, matches = 0;
      std::vector<std::uint32_t> expected = BruteForcePeaks(*model, scene, &hits, &matches);
      expected.erase(std::remove(expected.begin(), expected.end(), 0u), expected.end());
      ASSERT_EQ(stats.reference_points, scene.size());
      EXPECT_EQ(stats.hits, hits);
      EXPECT_EQ(stats.matches, matches);
      EXPECT_GT(matches, 1000);
      std::vector<std::uint32_t> got;
      for (const PoseHypothesis& h : hyps) got.push_back(static_cast<std::uint32_t>(h.votes));
      std::sort(expected.begin(), expected.end());
      std::sort(got.begin(), got.end());
      EXPECT_EQ(got, expected);
    }
  }
}

// With neighbouring keys and alpha smoothing, at every level the fast voter
// casts exactly the brute force's votes (the neighbouring keys' included)
// and finds the peaks of the smoothed accumulators.
TEST_P(PpfMatcherAtLevel, SpreadVotesEqualTheBruteForceVoter) {
  const float margin = 0.3f;
  for (std::size_t seed = 0; seed < scenes_->size(); ++seed) {
    const SceneSurflets& scene = (*scenes_)[seed];
    for (const PpfModel* model : {pruned_, full_}) {
      SCOPED_TRACE(::testing::Message() << ToString(model->mode()) << " scene " << seed);
      PpfVoteOptions vo;
      vo.reference_fraction = 1.0;
      vo.max_references = 0;  // the fraction, however large the scene
      vo.simd = GetParam();
      PpfVoteWorkspace ws;
      std::vector<PoseHypothesis> plain, hyps;
      const PpfVoteStats unspread = VotePoses(*model, scene, vo, ws, &plain);
      vo.spread_margin = margin;
      vo.spread_alpha = true;
      const PpfVoteStats stats = VotePoses(*model, scene, vo, ws, &hyps);
      std::int64_t hits = 0, matches = 0;
      std::vector<std::uint32_t> expected;
      for (int r = 0; r < scene.size(); ++r) {
        const std::vector<std::uint32_t> acc =
            SmoothedOverAlpha(BruteForceAccumulator(*model, scene, r, &hits, &matches, margin),
                              model->quantisation().num_alpha_bins);
        const std::uint32_t peak = *std::max_element(acc.begin(), acc.end());
        if (peak > 0) expected.push_back(peak);
      }
      EXPECT_EQ(stats.pairs, unspread.pairs);
      EXPECT_GT(stats.neighbour_lookups, 0);
      EXPECT_EQ(stats.hits, hits);
      EXPECT_EQ(stats.matches, matches);
      EXPECT_GT(stats.matches, unspread.matches);
      std::vector<std::uint32_t> got;
      for (const PoseHypothesis& h : hyps) got.push_back(static_cast<std::uint32_t>(h.votes));
      std::sort(expected.begin(), expected.end());
      std::sort(got.begin(), got.end());
      EXPECT_EQ(got, expected);
    }
  }
}

// At every level the hypotheses (several peaks per reference) are those of
// the scalar level bit for bit, in the same order, with the same counts.
TEST_P(PpfMatcherAtLevel, HypothesesEqualTheScalarOnesBitForBit) {
  for (std::size_t seed = 0; seed < scenes_->size(); ++seed) {
    for (const PpfModel* model : {pruned_, full_}) {
      SCOPED_TRACE(::testing::Message() << ToString(model->mode()) << " scene " << seed);
      PpfVoteOptions vo;
      vo.reference_fraction = 0.3;
      vo.max_references = 0;  // the fraction, however large the scene
      vo.peaks_per_reference = 3;
      vo.peak_ratio = 0.5;
      vo.seed = static_cast<std::uint32_t>(7 + seed);
      PpfVoteWorkspace ws;
      std::vector<PoseHypothesis> scalar, got;
      vo.simd = PpfSimdLevel::kScalar;
      const PpfVoteStats s0 = VotePoses(*model, (*scenes_)[seed], vo, ws, &scalar);
      vo.simd = GetParam();
      const PpfVoteStats s1 = VotePoses(*model, (*scenes_)[seed], vo, ws, &got);
      EXPECT_EQ(s1.reference_points, s0.reference_points);
      EXPECT_EQ(s1.pairs, s0.pairs);
      EXPECT_EQ(s1.hits, s0.hits);
      EXPECT_EQ(s1.matches, s0.matches);
      ASSERT_EQ(got.size(), scalar.size());
      ASSERT_GT(got.size(),
                static_cast<std::size_t>(s0.reference_points));  // extra peaks were found
      for (std::size_t k = 0; k < got.size(); ++k) {
        ASSERT_EQ(std::memcmp(got[k].X_SO.matrix().data(), scalar[k].X_SO.matrix().data(),
                              16 * sizeof(double)),
                  0)
            << "hypothesis " << k;
        ASSERT_EQ(got[k].votes, scalar[k].votes) << "hypothesis " << k;
      }
    }
  }
}

// Threads sharing the references give the one-thread hypotheses bit for
// bit, in the same order, with the same counts.
TEST_P(PpfMatcherAtLevel, ThreadsGiveTheOneThreadHypotheses) {
  for (std::size_t seed = 0; seed < scenes_->size(); ++seed) {
    SCOPED_TRACE(::testing::Message() << "scene " << seed);
    PpfVoteOptions vo;
    vo.reference_fraction = 0.3;
    vo.max_references = 0;  // the fraction, however large the scene
    vo.peaks_per_reference = 2;
    vo.simd = GetParam();
    PpfVoteWorkspace ws;
    std::vector<PoseHypothesis> one, three;
    const PpfVoteStats s1 = VotePoses(*pruned_, (*scenes_)[seed], vo, ws, &one);
    vo.threads = 3;
    const PpfVoteStats s3 = VotePoses(*pruned_, (*scenes_)[seed], vo, ws, &three);
    EXPECT_EQ(s3.reference_points, s1.reference_points);
    EXPECT_EQ(s3.pairs, s1.pairs);
    EXPECT_EQ(s3.matches, s1.matches);
    ASSERT_EQ(three.size(), one.size());
    for (std::size_t k = 0; k < one.size(); ++k) {
      ASSERT_EQ(std::memcmp(three[k].X_SO.matrix().data(), one[k].X_SO.matrix().data(),
                            16 * sizeof(double)),
                0)
          << "hypothesis " << k;
      ASSERT_EQ(three[k].votes, one[k].votes);
    }
  }
}

// Every scene point a reference, paired with every point: at every level
// the batch features, lookups and votes fill the accumulator, banked in 1,
// 2 or 4 copies, exactly as the scalar kernels do; folded, it equals the
// brute-force voter's accumulator cell for cell (hence the same peak).
TEST_P(PpfMatcherAtLevel, AccumulatorsEqualTheBruteForceOnes) {
  const ppf_simd::VoteKernels& kernels = ppf_simd::VoteKernelsFor(GetParam());
  const ppf_simd::VoteKernels& scalar = ppf_simd::VoteKernelsFor(PpfSimdLevel::kScalar);
  const SceneSurflets& scene = scenes_->front();
  const int n = scene.size();
  for (const PpfModel* model : {pruned_, full_}) {
    const PpfQuantisation& q = model->quantisation();
    const std::size_t cells = static_cast<std::size_t>(model->num_rows()) * q.num_alpha_bins;
    const std::size_t buffer =
        ppf_simd::kFlush + model->table().largest_range() + ppf_simd::kWideGroup;
    std::vector<std::uint32_t> keys(n), vote_cells(buffer), vote_weights(buffer);
    std::vector<std::uint16_t> phis(n), hit_phis(n);
    std::vector<PpfHashTable::Range> hits(n);
    std::int64_t brute_hits = 0, brute_matches = 0, votes = 0;
    int found_total = 0;
    for (int r = 0; r < n; ++r) {
      SCOPED_TRACE(::testing::Message() << ToString(model->mode()) << " reference " << r);
      const std::vector<std::uint32_t> brute =
          BruteForceAccumulator(*model, scene, r, &brute_hits, &brute_matches);
      const PpfReference ref = MakeReference(scene.point(r), scene.normal(r));
      ComputePairFeatures(ref, scene.x.data(), scene.y.data(), scene.z.data(), scene.nx.data(),
                          scene.ny.data(), scene.nz.data(), n, q, keys.data(), phis.data(),
                          GetParam());
      const int found = model->table().FindHits(keys.data(), phis.data(), n, hits.data(),
                                                hit_phis.data(), GetParam());
      found_total += found;
      for (int banks : {1, 2, 4}) {
        ppf_simd::VoteLayout v;
        v.num_alpha = static_cast<std::uint32_t>(q.num_alpha_bins);
        v.bank_mask = banks - 1;
        for (int i = 0; i < 32; ++i)
          v.bank_offset[i] = static_cast<std::uint32_t>((i & (banks - 1)) * cells);
        std::vector<std::uint32_t> acc(banks * cells, 0), expected(banks * cells, 0);
        const std::int64_t cast =
            kernels.cast_votes(hits.data(), hit_phis.data(), found, v, acc.data(),
                               vote_cells.data(), vote_weights.data());
        EXPECT_EQ(cast, scalar.cast_votes(hits.data(), hit_phis.data(), found, v, expected.data(),
                                          vote_cells.data(), vote_weights.data()));
        ASSERT_EQ(acc, expected) << banks << " banks";
        const std::uint32_t best = kernels.fold_banks(acc.data(), banks, cells);
        ASSERT_TRUE(std::equal(brute.begin(), brute.end(), acc.begin())) << banks << " banks";
        EXPECT_EQ(best, *std::max_element(brute.begin(), brute.end())) << banks << " banks";
        if (banks == 1) votes += cast;
      }
    }
    EXPECT_EQ(found_total, brute_hits);
    EXPECT_EQ(votes, brute_matches);
    EXPECT_GT(brute_matches, 1000);
  }
}

INSTANTIATE_TEST_SUITE_P(Levels, PpfMatcherAtLevel, testing::AllPpfSimdLevels(),
                         testing::PpfSimdLevelName);

}  // namespace
}  // namespace kg
