#include "runtime/ppf/ppf_simd.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "runtime/common/error.h"
#include "runtime/ppf/ppf_hash_table.h"
#include "runtime/ppf/ppf_matcher.h"
#include "runtime/ppf/simd/ppf_vote_kernels.h"
#include "tests/testing/ppf_simd_levels.h"

namespace kg {
namespace {

using ppf_simd::VoteKernels;
using ppf_simd::VoteKernelsFor;
using ppf_simd::VoteLayout;

constexpr PpfSimdLevel kConcreteLevels[] = {PpfSimdLevel::kScalar, PpfSimdLevel::kAvx2,
                                            PpfSimdLevel::kAvx512};

TEST(PpfSimd, LevelsAreListedScalarFirstAndAutoIsTheBest) {
  const std::vector<PpfSimdLevel> levels = SupportedPpfSimdLevels();
  ASSERT_FALSE(levels.empty());
  EXPECT_EQ(levels.front(), PpfSimdLevel::kScalar);
  EXPECT_TRUE(std::is_sorted(levels.begin(), levels.end()));
  EXPECT_EQ(ResolvePpfSimdLevel(PpfSimdLevel::kAuto), levels.back());
  EXPECT_TRUE(IsPpfSimdLevelSupported(PpfSimdLevel::kAuto));
  for (PpfSimdLevel level : kConcreteLevels) {
    const bool listed = std::find(levels.begin(), levels.end(), level) != levels.end();
    EXPECT_EQ(IsPpfSimdLevelSupported(level), listed) << ToString(level);
    EXPECT_EQ(ResolvePpfSimdLevel(level), level);
  }
  EXPECT_EQ(ToString(PpfSimdLevel::kAuto), "auto");
  EXPECT_EQ(ToString(PpfSimdLevel::kScalar), "scalar");
  EXPECT_EQ(ToString(PpfSimdLevel::kAvx2), "avx2");
  EXPECT_EQ(ToString(PpfSimdLevel::kAvx512), "avx512");
}

#if defined(__x86_64__) && defined(__GNUC__)
// The build must not drop a variant this CPU runs (every test of it would
// then skip): GCC and Clang on x86-64 compile them all.
TEST(PpfSimd, EveryVariantTheCpuRunsIsSupported) {
  __builtin_cpu_init();
  const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("popcnt");
  EXPECT_EQ(IsPpfSimdLevelSupported(PpfSimdLevel::kAvx2), avx2);
  EXPECT_EQ(IsPpfSimdLevelSupported(PpfSimdLevel::kAvx512),
            avx2 && __builtin_cpu_supports("avx512f"));
}
#endif

TEST(PpfSimd, UnsupportedLevelsAreRejected) {
  std::vector<PpfSimdLevel> rejected = {static_cast<PpfSimdLevel>(42)};
  for (PpfSimdLevel level : kConcreteLevels) {
    if (!IsPpfSimdLevelSupported(level)) rejected.push_back(level);
  }
  const PpfHashTable table;
  const std::uint32_t key = 0;
  const std::uint16_t phi = 0;
  PpfHashTable::Range hit;
  std::uint16_t hit_phi = 0;
  for (PpfSimdLevel level : rejected) {
    SCOPED_TRACE(static_cast<int>(level));
    EXPECT_FALSE(IsPpfSimdLevelSupported(level));
    EXPECT_THROW(VoteKernelsFor(level), ArgumentError);
    EXPECT_THROW(table.FindHits(&key, &phi, 1, &hit, &hit_phi, level), ArgumentError);
    PpfVoteOptions options;
    options.simd = level;
    std::string why;
    EXPECT_FALSE(options.IsValid(&why));
    EXPECT_NE(why.find("simd"), std::string::npos) << why;
  }
}

class PpfVoteKernelsAtLevel : public testing::PpfSimdLevelTest<> {};

// A table of `num_keys` random keys with ranges of 1 .. max_range random
// entries (rows below `rows`, any planar angle, weights 1 .. 9), and
// `num_hits` lookups of random present keys with random scene angles.
struct RandomHits {
  PpfHashTable table;
  std::vector<PpfHashTable::Range> hits;
  std::vector<std::uint16_t> phis;
};

RandomHits MakeRandomHits(std::mt19937& rng, int num_keys, int max_range, std::uint32_t rows,
                          int num_hits) {
  const std::uint64_t key_space = 21 * 30 * 30 * 30;
  std::vector<std::uint32_t> keys;
  std::uniform_int_distribution<std::uint32_t> key_dist(0, key_space - 1);
  while (static_cast<int>(keys.size()) < num_keys) keys.push_back(key_dist(rng));
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  std::vector<std::uint32_t> offsets = {0};
  std::vector<PpfEntry> entries;
  std::uniform_int_distribution<int> size_dist(1, max_range);
  for (std::size_t s = 0; s < keys.size(); ++s) {
    for (int k = size_dist(rng); k > 0; --k) {
      entries.push_back(PpfEntry{static_cast<std::uint32_t>(rng() % rows),
                                 static_cast<std::uint16_t>(rng() & 0xFFFF),
                                 static_cast<std::uint16_t>(1 + rng() % 9)});
    }
    offsets.push_back(static_cast<std::uint32_t>(entries.size()));
  }
  RandomHits r{PpfHashTable(keys, offsets, entries, key_space), {}, {}};
  std::uniform_int_distribution<std::size_t> pick(0, keys.size() - 1);
  for (int h = 0; h < num_hits; ++h) {
    r.hits.push_back(r.table.Find(keys[pick(rng)]));
    r.phis.push_back(static_cast<std::uint16_t>(rng() & 0xFFFF));
  }
  return r;
}

VoteLayout MakeLayout(std::uint32_t num_alpha, int banks, std::size_t cells) {
  VoteLayout v;
  v.num_alpha = num_alpha;
  v.bank_mask = banks - 1;
  for (int i = 0; i < 32; ++i)
    v.bank_offset[i] = static_cast<std::uint32_t>((i & (banks - 1)) * cells);
  return v;
}

// Casts the votes of `r` with kernels `k` into a fresh (banks x cells)
// accumulator; returns it, and the votes cast in *votes.
std::vector<std::uint32_t> Cast(const VoteKernels& k, const RandomHits& r, const VoteLayout& v,
                                int banks, std::size_t cells, std::int64_t* votes) {
  std::vector<std::uint32_t> acc(banks * cells, 0);
  const std::size_t buffer = ppf_simd::kFlush + r.table.largest_range() + ppf_simd::kWideGroup;
  std::vector<std::uint32_t> vote_cells(buffer), vote_weights(buffer);
  *votes = k.cast_votes(r.hits.data(), r.phis.data(), static_cast<int>(r.hits.size()), v,
                        acc.data(), vote_cells.data(), vote_weights.data());
  return acc;
}

// Random ranges (short, a group long, several groups long), alpha bin
// counts and bank counts: the banked accumulator equals the scalar
// kernel's cell for cell, and folded it equals the brute-force sum of the
// votes, with its maximum returned.
TEST_P(PpfVoteKernelsAtLevel, CastVotesAndFoldBanksFillTheBruteForceAccumulator) {
  const VoteKernels& kernels = VoteKernelsFor(GetParam());
  const VoteKernels& scalar = VoteKernelsFor(PpfSimdLevel::kScalar);
  std::mt19937 rng(29);
  int trials = 0, flushed = 0;
  for (int max_range : {1, 7, 8, 9, 16, 17, 40, 150}) {
    for (std::uint32_t num_alpha : {4u, 30u, 45u, 360u}) {
      for (int banks : {1, 2, 4}) {
        SCOPED_TRACE(::testing::Message() << "max_range " << max_range << " num_alpha " << num_alpha
                                          << " banks " << banks);
        const std::uint32_t rows = 1 + rng() % 300;
        const RandomHits r = MakeRandomHits(rng, 400, max_range, rows, 1 + rng() % 1500);
        const std::size_t cells = rows * num_alpha;
        const VoteLayout v = MakeLayout(num_alpha, banks, cells);
        std::int64_t votes = 0, scalar_votes = 0;
        std::vector<std::uint32_t> acc = Cast(kernels, r, v, banks, cells, &votes);
        const std::vector<std::uint32_t> expected_banks =
            Cast(scalar, r, v, banks, cells, &scalar_votes);
        ASSERT_EQ(acc, expected_banks);
        std::vector<std::uint32_t> brute(cells, 0);
        std::int64_t entries = 0;
        for (std::size_t h = 0; h < r.hits.size(); ++h) {
          for (const PpfEntry* e = r.hits[h].begin; e != r.hits[h].end; ++e) {
            const std::uint32_t diff = static_cast<std::uint16_t>(r.phis[h] - e->phi);
            brute[e->row * num_alpha + ((diff * num_alpha) >> 16)] += e->weight;
            ++entries;
          }
        }
        EXPECT_EQ(votes, entries);
        EXPECT_EQ(scalar_votes, entries);
        const std::uint32_t best = kernels.fold_banks(acc.data(), banks, cells);
        EXPECT_EQ(best, *std::max_element(brute.begin(), brute.end()));
        ASSERT_TRUE(std::equal(brute.begin(), brute.end(), acc.begin()));
        EXPECT_TRUE(
            std::all_of(acc.begin() + cells, acc.end(), [](std::uint32_t c) { return c == 0; }));
        ++trials;
        flushed += entries > ppf_simd::kFlush ? 1 : 0;
      }
    }
  }
  EXPECT_GT(flushed, trials / 2) << "most trials must flush the vote buffer";
}

TEST_P(PpfVoteKernelsAtLevel, FoldBanksSumsTheBanksAndFindsTheMaximum) {
  const VoteKernels& kernels = VoteKernelsFor(GetParam());
  std::mt19937 rng(31);
  for (std::size_t cells : {1, 7, 8, 15, 16, 17, 33, 1000, 1021, 40960 / 4 - 1}) {
    for (int banks : {1, 2, 4}) {
      SCOPED_TRACE(::testing::Message() << "cells " << cells << " banks " << banks);
      std::vector<std::uint32_t> acc(banks * cells);
      for (std::uint32_t& c : acc) c = rng() % (rng() % 2 ? 1u << 20 : 5u);
      std::vector<std::uint32_t> expected(cells, 0);
      for (int b = 0; b < banks; ++b) {
        for (std::size_t c = 0; c < cells; ++c) expected[c] += acc[b * cells + c];
      }
      const std::uint32_t best = kernels.fold_banks(acc.data(), banks, cells);
      EXPECT_EQ(best, *std::max_element(expected.begin(), expected.end()));
      ASSERT_TRUE(std::equal(expected.begin(), expected.end(), acc.begin()));
      EXPECT_TRUE(
          std::all_of(acc.begin() + cells, acc.end(), [](std::uint32_t c) { return c == 0; }));
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Levels, PpfVoteKernelsAtLevel, testing::AllPpfSimdLevels(),
                         testing::PpfSimdLevelName);

}  // namespace
}  // namespace kg
