#include "runtime/ppf/ppf_hash_table.h"

#include <algorithm>
#include <map>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include "runtime/common/error.h"

namespace kg {
namespace {

struct Stored {
  std::uint32_t key;
  PpfEntry entry;
};

// Random (key, entry) pairs laid out the way the builder lays them out.
PpfHashTable MakeTable(const std::vector<Stored>& stored, std::uint64_t key_space) {
  std::vector<Stored> sorted = stored;
  std::stable_sort(sorted.begin(), sorted.end(), [](const Stored& a, const Stored& b) { return a.key < b.key; });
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

bool Same(const PpfEntry& a, const PpfEntry& b) { return a.row == b.row && a.phi == b.phi && a.weight == b.weight; }

TEST(PpfHashTable, FindReturnsExactlyTheBruteForceMatches) {
  std::mt19937 rng(17);
  const std::uint64_t key_space = 21 * 30 * 30 * 30;
  for (int trial = 0; trial < 3; ++trial) {
    std::uniform_int_distribution<std::uint32_t> key_dist(0, trial == 0 ? 200 : key_space - 1);
    std::vector<Stored> stored(trial == 2 ? 1 : 20000);
    for (std::size_t i = 0; i < stored.size(); ++i) {
      stored[i].key = key_dist(rng);
      stored[i].entry = PpfEntry{static_cast<std::uint32_t>(i % 977), static_cast<std::uint16_t>(rng() & 0xFFFF),
                                 static_cast<std::uint16_t>(1 + rng() % 9)};
    }
    const PpfHashTable table = MakeTable(stored, key_space);
    // Every key of the key space (hits and misses), against a linear scan.
    std::vector<std::vector<PpfEntry>> brute(key_space);
    for (const Stored& s : stored) brute[s.key].push_back(s.entry);
    for (std::uint32_t key = 0; key < key_space; ++key) {
      const PpfHashTable::Range r = table.Find(key);
      ASSERT_EQ(r.size(), brute[key].size()) << "key " << key;
      for (std::size_t k = 0; k < r.size(); ++k) ASSERT_TRUE(Same(r.begin[k], brute[key][k])) << "key " << key;
    }
    EXPECT_TRUE(table.Find(0xFFFFFFFFu).empty());
    EXPECT_TRUE(table.Find(static_cast<std::uint32_t>(key_space)).empty());

    // The batch lookup keeps exactly the non-empty brute-force matches, in
    // order, with their planar angles; invalid keys in the batch miss.
    std::vector<std::uint32_t> batch;
    for (std::uint32_t key = 0; key < key_space; ++key) {
      batch.push_back(key);
      if (key % 1000 == 0) batch.push_back(key % 2000 == 0 ? 0xFFFFFFFFu : static_cast<std::uint32_t>(key_space));
    }
    std::vector<std::uint16_t> phis(batch.size());
    for (std::size_t i = 0; i < phis.size(); ++i) phis[i] = static_cast<std::uint16_t>(i * 7919);
    std::vector<PpfHashTable::Range> hits(batch.size());
    std::vector<std::uint16_t> hit_phis(batch.size());
    const int found = table.FindHits(batch.data(), phis.data(), static_cast<int>(batch.size()), hits.data(),
                                     hit_phis.data());
    int expected = 0;
    for (std::size_t i = 0; i < batch.size(); ++i) {
      if (batch[i] >= key_space || brute[batch[i]].empty()) continue;
      ASSERT_LT(expected, found);
      const PpfHashTable::Range r = hits[expected];
      ASSERT_EQ(r.size(), brute[batch[i]].size()) << "key " << batch[i];
      for (std::size_t k = 0; k < r.size(); ++k) ASSERT_TRUE(Same(r.begin[k], brute[batch[i]][k])) << "key " << batch[i];
      EXPECT_EQ(hit_phis[expected], phis[i]);
      ++expected;
    }
    EXPECT_EQ(found, expected);
  }
}

TEST(PpfHashTable, RejectsMalformedArrays) {
  const std::vector<PpfEntry> two(2, PpfEntry{0, 0, 1});
  EXPECT_THROW(PpfHashTable({3, 2}, {0, 1, 2}, two, 100), ArgumentError);   // not increasing
  EXPECT_THROW(PpfHashTable({1, 2}, {0, 1}, two, 100), ArgumentError);      // offsets too short
  EXPECT_THROW(PpfHashTable({1, 2}, {0, 1, 3}, two, 100), ArgumentError);   // offsets past the end
  EXPECT_THROW(PpfHashTable({1, 2}, {0, 0, 2}, two, 100), ArgumentError);   // empty slot
  EXPECT_THROW(PpfHashTable({1, 200}, {0, 1, 2}, two, 100), ArgumentError); // key beyond key space
  EXPECT_NO_THROW(PpfHashTable({1, 2}, {0, 1, 2}, two, 100));
  EXPECT_NO_THROW(PpfHashTable({}, {0}, {}, 100));
}

}  // namespace
}  // namespace kg
