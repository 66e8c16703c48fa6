#pragma once
// The global model description of Drost et al.: discrete point pair feature
// -> list of model surflet pairs, as flat arrays (no node-based map).
//
// Layout: `keys` (K, sorted, unique), `offsets` (K + 1) and `entries` (E):
// the pairs of keys[s] are entries[offsets[s], offsets[s + 1]). A lookup
// finds the slot s of a key through a bitmap over the whole key space with a
// running popcount rank per 64 keys (16 bytes per 64 keys: 140 KB for the
// default 21 x 30^3 key space), so a miss costs one cache line and a hit two
// plus the entries themselves.

#include <cstdint>
#include <vector>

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
  struct Range {
    const PpfEntry* begin = nullptr;
    const PpfEntry* end = nullptr;
    bool empty() const { return begin == end; }
    std::size_t size() const { return static_cast<std::size_t>(end - begin); }
  };

  PpfHashTable() = default;
  // Takes the three arrays (see the layout above); `key_space` bounds the
  // keys. Throws kg::ArgumentError naming the array when keys are not
  // strictly increasing or not below key_space, or offsets are not a
  // non-decreasing partition of the entries.
  PpfHashTable(std::vector<std::uint32_t> keys, std::vector<std::uint32_t> offsets, std::vector<PpfEntry> entries,
               std::uint64_t key_space);

  // The entries stored under `key` (empty for an absent or invalid key).
  Range Find(std::uint32_t key) const {
    if (key >= key_space_) return {};
    const Block& b = blocks_[key >> 6];
    const std::uint64_t bit = 1ull << (key & 63);
    if (!(b.bits & bit)) return {};
    const std::uint32_t slot = b.rank + PopCount(b.bits & (bit - 1));
    return {entries_.data() + offsets_[slot], entries_.data() + offsets_[slot + 1]};
  }

  const std::vector<std::uint32_t>& keys() const { return keys_; }        // (K)
  const std::vector<std::uint32_t>& offsets() const { return offsets_; }  // (K + 1)
  const std::vector<PpfEntry>& entries() const { return entries_; }       // (E)
  std::uint64_t key_space() const { return key_space_; }
  // Bytes of the lookup structures and entries.
  std::size_t MemoryBytes() const;

 private:
  // Bit count without a libgcc call (the baseline x86-64 target has no popcnt).
  static std::uint32_t PopCount(std::uint64_t x) {
    x = x - ((x >> 1) & 0x5555555555555555ull);
    x = (x & 0x3333333333333333ull) + ((x >> 2) & 0x3333333333333333ull);
    x = (x + (x >> 4)) & 0x0F0F0F0F0F0F0F0Full;
    return static_cast<std::uint32_t>((x * 0x0101010101010101ull) >> 56);
  }
  struct Block {
    std::uint64_t bits = 0;  // presence of keys 64 b .. 64 b + 63
    std::uint32_t rank = 0;  // number of present keys before this block
  };
  std::vector<std::uint32_t> keys_;
  std::vector<std::uint32_t> offsets_;
  std::vector<PpfEntry> entries_;
  std::vector<Block> blocks_;
  std::uint64_t key_space_ = 0;
};

}  // namespace kg
