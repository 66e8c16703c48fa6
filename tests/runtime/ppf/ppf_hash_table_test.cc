#include "runtime/ppf/ppf_hash_table.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>

#include "runtime/common/error.h"
#include "tests/testing/ppf_simd_levels.h"

namespace kg {
namespace {

struct Stored {
  std::uint32_t key;
  PpfEntry entry;
};

// Random (key, entry) pairs laid out the way the builder lays them out.
PpfHashTable MakeTable(const std::vector<Stored>& stored, std::uint64_t key_space) {
  std::vector<Stored> sorted = stored;
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const Stored& a, const Stored& b) { return a.key < b.key; });
  std::vector<std::uint32_t> keys, offsets{0};
  std::vector<PpfEntry> entries;
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    if (i == 0 || sorted[i].key != sorted[i - 1].key) {
      if (i > 0) offsets.push_back(static_cast<std::uint32_t>(entries.size()));
      keys.push_back(sorted[i].key);
    }
    entries.push_back(sorted[i].entry);
  }
  if (!sorted.empty()) offsets.push_back(static_cast<std::uint32_t>(entries.size()));
  return PpfHashTable(keys, offsets, entries, key_space);
}

bool Same(const PpfEntry& a, const PpfEntry& b) {
  return a.row == b.row && a.phi == b.phi && a.weight == b.weight;
}

// Random stored pairs: trial 0 crowds 20000 pairs onto 201 keys (long
// ranges), trial 1 spreads them over the key space, trial 2 stores one.
std::vector<Stored> RandomStored(std::mt19937& rng, int trial, std::uint64_t key_space) {
  std::uniform_int_distribution<std::uint32_t> key_dist(0, trial == 0 ? 200 : key_space - 1);
  std::vector<Stored> stored(trial == 2 ? 1 : 20000);
  for (std::size_t i = 0; i < stored.size(); ++i) {
    stored[i].key = key_dist(rng);
    stored[i].entry =
        PpfEntry{static_cast<std::uint32_t>(i % 977), static_cast<std::uint16_t>(rng() & 0xFFFF),
                 static_cast<std::uint16_t>(1 + rng() % 9)};
  }
  return stored;
}

TEST(PpfHashTable, FindReturnsExactlyTheBruteForceMatches) {
  std::mt19937 rng(17);
  const std::uint64_t key_space = 21 * 30 * 30 * 30;
  for (int trial = 0; trial < 3; ++trial) {
    const std::vector<Stored> stored = RandomStored(rng, trial, key_space);
    const PpfHashTable table = MakeTable(stored, key_space);
    // Every key of the key space (hits and misses), against a linear scan.
    std::vector<std::vector<PpfEntry>> brute(key_space);
    for (const Stored& s : stored) brute[s.key].push_back(s.entry);
    for (std::uint32_t key = 0; key < key_space; ++key) {
      const PpfHashTable::Range r = table.Find(key);
      ASSERT_EQ(r.size(), brute[key].size()) << "key " << key;
      for (std::size_t k = 0; k < r.size(); ++k)
        ASSERT_TRUE(Same(r.begin[k], brute[key][k])) << "key " << key;
    }
    EXPECT_TRUE(table.Find(0xFFFFFFFFu).empty());
    EXPECT_TRUE(table.Find(static_cast<std::uint32_t>(key_space)).empty());
  }
}

class PpfHashTableAtLevel : public testing::PpfSimdLevelTest<> {};

// At every level the batch lookup keeps exactly the non-empty Find results,
// in order, with their planar angles (invalid keys in the batch miss), and
// returns what the scalar level returns: the whole key space in one batch,
// then many random batches of random lengths.
TEST_P(PpfHashTableAtLevel, FindHitsKeepsExactlyTheHitsOfFind) {
  std::mt19937 rng(19);
  const std::uint64_t key_space = 21 * 30 * 30 * 30;
  for (int trial = 0; trial < 3; ++trial) {
    SCOPED_TRACE(::testing::Message() << "trial " << trial);
    const PpfHashTable table = MakeTable(RandomStored(rng, trial, key_space), key_space);
    std::vector<std::uint32_t> whole;
    for (std::uint32_t key = 0; key < key_space; ++key) {
      whole.push_back(key);
      if (key % 1000 == 0)
        whole.push_back(key % 2000 == 0 ? 0xFFFFFFFFu : static_cast<std::uint32_t>(key_space));
    }
    std::vector<std::vector<std::uint32_t>> batches = {whole};
    std::uniform_int_distribution<std::uint32_t> key_dist(0, key_space + 5);
    for (int b = 0; b < 200; ++b) {
      std::vector<std::uint32_t> batch(rng() % 300);
      for (std::uint32_t& key : batch)
        key = rng() % 4 == 0 ? table.keys()[rng() % table.keys().size()] : key_dist(rng);
      batches.push_back(batch);
    }
    for (const std::vector<std::uint32_t>& batch : batches) {
      const int count = static_cast<int>(batch.size());
      std::vector<std::uint16_t> phis(count);
      for (std::uint16_t& phi : phis) phi = static_cast<std::uint16_t>(rng());
      std::vector<PpfHashTable::Range> hits(count), scalar_hits(count);
      std::vector<std::uint16_t> hit_phis(count), scalar_hit_phis(count);
      const int found = table.FindHits(batch.data(), phis.data(), count, hits.data(),
                                       hit_phis.data(), GetParam());
      const int scalar_found = table.FindHits(batch.data(), phis.data(), count, scalar_hits.data(),
                                              scalar_hit_phis.data(), PpfSimdLevel::kScalar);
      int expected = 0;
      for (int i = 0; i < count; ++i) {
        const PpfHashTable::Range r = table.Find(batch[i]);
        if (r.empty()) continue;
        ASSERT_LT(expected, found);
        ASSERT_EQ(hits[expected].begin, r.begin) << "key " << batch[i];
        ASSERT_EQ(hits[expected].end, r.end) << "key " << batch[i];
        ASSERT_EQ(hit_phis[expected], phis[i]);
        ++expected;
      }
      ASSERT_EQ(found, expected);
      ASSERT_EQ(scalar_found, found);
      for (int h = 0; h < found; ++h) {
        ASSERT_EQ(hits[h].begin, scalar_hits[h].begin);
        ASSERT_EQ(hits[h].end, scalar_hits[h].end);
        ASSERT_EQ(hit_phis[h], scalar_hit_phis[h]);
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Levels, PpfHashTableAtLevel, testing::AllPpfSimdLevels(),
                         testing::PpfSimdLevelName);

TEST(PpfHashTable, RejectsMalformedArrays) {
  const std::vector<PpfEntry> two(2, PpfEntry{0, 0, 1});
  EXPECT_THROW(PpfHashTable({3, 2}, {0, 1, 2}, two, 100), ArgumentError);    // not increasing
  EXPECT_THROW(PpfHashTable({1, 2}, {0, 1}, two, 100), ArgumentError);       // offsets too short
  EXPECT_THROW(PpfHashTable({1, 2}, {0, 1, 3}, two, 100), ArgumentError);    // offsets past the end
  EXPECT_THROW(PpfHashTable({1, 2}, {0, 0, 2}, two, 100), ArgumentError);    // empty slot
  EXPECT_THROW(PpfHashTable({1, 200}, {0, 1, 2}, two, 100), ArgumentError);  // key beyond key space
  EXPECT_NO_THROW(PpfHashTable({1, 2}, {0, 1, 2}, two, 100));
  EXPECT_NO_THROW(PpfHashTable({}, {0}, {}, 100));
}

}  // namespace
}  // namespace kg
