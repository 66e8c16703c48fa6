#pragma once
// The global model description of Drost et al.: discrete point pair feature
// -> list of model surflet pairs, as flat arrays (no node-based map).
//
// Layout: `keys` (K, sorted, unique), `offsets` (K + 1) and `entries` (E):
// the pairs of keys[s] are entries[offsets[s], offsets[s + 1]). A lookup
// finds the slot s of a key through a bitmap over the whole key space with a
// running popcount rank per 64 keys (16 bytes per 64 keys: 140 KB for the
// default 21 x 30^3 key space), so a miss costs one cache line and a hit two
// plus the entries themselves. The entry array is followed by
// kEntryPadding zero entries (row 0, phi 0, weight 0), so that a vote loop
// may read a whole group of entries past the end of any range.

#include <cstdint>
#include <vector>

#include "runtime/ppf/ppf_simd.h"

namespace kg {

// One stored model pair, as the voting loop reads it.
struct PpfEntry {
  std::uint32_t row;     // accumulator row: column of PpfModel::row_points()
  std::uint16_t phi;     // quantised planar angle of the model pair (see ppf_feature.h)
  std::uint16_t weight;  // model pairs this entry stands for (1 unless symmetry-pruned)
};
static_assert(sizeof(PpfEntry) == 8, "PpfEntry must stay 8 bytes");

class PpfHashTable {
 public:
  // Entries readable past the end of the last range (weight 0).
  static constexpr std::size_t kEntryPadding = 16;

  struct Range {
    const PpfEntry* begin = nullptr;
    const PpfEntry* end = nullptr;
    bool empty() const { return begin == end; }
    std::size_t size() const { return static_cast<std::size_t>(end - begin); }
  };
  // A read-only view of an array (the stored part of a padded one).
  template <typename T>
  struct View {
    const T* data = nullptr;
    std::size_t count = 0;
    const T* begin() const { return data; }
    const T* end() const { return data + count; }
    std::size_t size() const { return count; }
    bool empty() const { return count == 0; }
    const T& operator[](std::size_t i) const { return data[i]; }
    const T& front() const { return data[0]; }
    const T& back() const { return data[count - 1]; }
  };

  // 64 keys of the presence bitmap.
  struct Block {
    std::uint64_t bits = 0;  // presence of keys 64 b .. 64 b + 63
    std::uint32_t rank = 0;  // number of present keys before this block
  };
  // The lookup arrays as plain pointers (valid while the table lives): what
  // Find and the batch lookup kernels (runtime/ppf/simd/) read.
  struct Index {
    const Block* blocks;           // (key_space / 64 + 1)
    const std::uint32_t* offsets;  // (K + 2): see offsets_
    const PpfEntry* entries;       // (E + kEntryPadding)
    std::uint64_t key_space;
    std::uint32_t absent_slot;  // K

    // Bit count without a libgcc call (the baseline x86-64 target has no popcnt).
    static std::uint32_t PopCount(std::uint64_t x) {
      x = x - ((x >> 1) & 0x5555555555555555ull);
      x = (x & 0x3333333333333333ull) + ((x >> 2) & 0x3333333333333333ull);
      x = (x + (x >> 4)) & 0x0F0F0F0F0F0F0F0Full;
      return static_cast<std::uint32_t>((x * 0x0101010101010101ull) >> 56);
    }
    // The entries stored under `key` (see PpfHashTable::Find).
    // kHardwarePopCount: the popcnt instruction, only in code compiled for it.
    template <bool kHardwarePopCount>
    __attribute__((always_inline)) Range Find(std::uint32_t key) const {
      // An invalid key reads key_space, whose bit is clear (blocks has a
      // block past the key space). A mask instead of a condition below, so
      // that the compiler emits no branch on presence.
      const std::uint64_t k = key < key_space ? key : key_space;
      const Block& b = blocks[k >> 6];
      const std::uint64_t bits = b.bits;
      const std::uint64_t below = bits & ((1ull << (k & 63)) - 1);
      const std::uint32_t present =
          0u - static_cast<std::uint32_t>((bits >> (k & 63)) & 1);  // all ones or zero
      const std::uint32_t count = kHardwarePopCount
                                      ? static_cast<std::uint32_t>(__builtin_popcountll(below))
                                      : PopCount(below);
      const std::uint32_t slot = absent_slot + ((b.rank + count - absent_slot) & present);
      return {entries + offsets[slot], entries + offsets[slot + 1]};
    }
  };

  PpfHashTable() = default;
  // Takes the three arrays (see the layout above); `key_space` bounds the
  // keys. Throws kg::ArgumentError naming the array when keys are not
  // strictly increasing or not below key_space, or offsets are not a
  // non-decreasing partition of the entries.
  PpfHashTable(std::vector<std::uint32_t> keys, std::vector<std::uint32_t> offsets,
               std::vector<PpfEntry> entries, std::uint64_t key_space);

  // The entries stored under `key` (empty for an absent or invalid key).
  // Branch-free (an absent key reads the sentinel slot K, whose range is
  // empty), so that the misses of a noisy scene cost no mispredictions.
  Range Find(std::uint32_t key) const { return index().Find<false>(key); }

  // Find for count keys at once, keeping only the hits: for every i with a
  // non-empty Find(keys[i]), in order, appends that range to `hits` and
  // phis[i] to `hit_phis`; returns their number. Prefetches the first
  // entries of every hit. `hits` and `hit_phis` hold `count` elements.
  // `simd` picks the kernel (hardware popcount from kAvx2; every level gives
  // the same results). Throws kg::ArgumentError for a level this CPU lacks.
  int FindHits(const std::uint32_t* keys, const std::uint16_t* phis, int count, Range* hits,
               std::uint16_t* hit_phis, PpfSimdLevel simd = PpfSimdLevel::kAuto) const;

  const std::vector<std::uint32_t>& keys() const { return keys_; }                        // (K)
  View<std::uint32_t> offsets() const { return {offsets_.data(), offsets_.size() - 1}; }  // (K + 1)
  View<PpfEntry> entries() const { return {entries_.data(), num_entries_}; }              // (E)
  std::uint64_t key_space() const { return key_space_; }
  // Entries of the largest range.
  std::size_t largest_range() const { return largest_range_; }
  // Bytes of the lookup structures and entries.
  std::size_t MemoryBytes() const;
  Index index() const {
    return {blocks_.data(), offsets_.data(), entries_.data(), key_space_, absent_slot_};
  }

 private:
  std::vector<std::uint32_t> keys_;
  // (K + 2): the K + 1 given offsets and E (sentinel slot K: empty)
  std::vector<std::uint32_t> offsets_ = {0, 0};
  std::uint32_t absent_slot_ = 0;                                         // K
  std::vector<PpfEntry> entries_ = std::vector<PpfEntry>(kEntryPadding);  // (E + kEntryPadding)
  std::size_t num_entries_ = 0;                                           // E
  std::size_t largest_range_ = 0;
  std::vector<Block> blocks_ = std::vector<Block>(1);  // (key_space / 64 + 1)
  std::uint64_t key_space_ = 0;
};

}  // namespace kg
