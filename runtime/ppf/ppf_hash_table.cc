#include "runtime/ppf/ppf_hash_table.h"

#include <algorithm>

#include "runtime/common/error.h"
#include "runtime/ppf/simd/ppf_vote_kernels.h"

namespace kg {

PpfHashTable::PpfHashTable(std::vector<std::uint32_t> keys, std::vector<std::uint32_t> offsets,
                           std::vector<PpfEntry> entries, std::uint64_t key_space)
    : keys_(std::move(keys)),
      offsets_(std::move(offsets)),
      entries_(std::move(entries)),
      key_space_(key_space) {
  KG_CHECK_ARG(key_space_ > 0 && key_space_ < (1ull << 31), "key_space must be in (0, 2^31), got ",
               key_space_);
  KG_CHECK_ARG(offsets_.size() == keys_.size() + 1,
               "offsets must have keys.size() + 1 = ", keys_.size() + 1, " elements, got ",
               offsets_.size());
  KG_CHECK_ARG(offsets_.front() == 0, "offsets must start at 0, got ", offsets_.front());
  KG_CHECK_ARG(offsets_.back() == entries_.size(),
               "offsets must end at entries.size() = ", entries_.size(), ", got ", offsets_.back());
  for (std::size_t s = 0; s < keys_.size(); ++s) {
    KG_CHECK_ARG(keys_[s] < key_space_, "keys[", s, "] = ", keys_[s],
                 " is not below the key space ", key_space_);
    KG_CHECK_ARG(s == 0 || keys_[s] > keys_[s - 1], "keys must be strictly increasing (keys[", s,
                 "] = ", keys_[s], " after ", keys_[s - 1], ")");
    KG_CHECK_ARG(offsets_[s + 1] > offsets_[s], "offsets must be strictly increasing (slot ", s,
                 " is empty)");
    largest_range_ = std::max<std::size_t>(largest_range_, offsets_[s + 1] - offsets_[s]);
  }
  absent_slot_ = static_cast<std::uint32_t>(keys_.size());
  offsets_.push_back(offsets_.back());
  num_entries_ = entries_.size();
  entries_.resize(num_entries_ + kEntryPadding, PpfEntry{0, 0, 0});
  blocks_.assign(key_space_ / 64 + 1, Block{});
  for (std::uint32_t k : keys_) blocks_[k >> 6].bits |= 1ull << (k & 63);
  std::uint32_t rank = 0;
  for (Block& b : blocks_) {
    b.rank = rank;
    rank += Index::PopCount(b.bits);
  }
}

int PpfHashTable::FindHits(const std::uint32_t* keys, const std::uint16_t* phis, int count,
                           Range* hits, std::uint16_t* hit_phis, PpfSimdLevel simd) const {
  return ppf_simd::VoteKernelsFor(simd).find_hits(index(), keys, phis, count, hits, hit_phis);
}

std::size_t PpfHashTable::MemoryBytes() const {
  return keys_.size() * sizeof(std::uint32_t) + offsets_.size() * sizeof(std::uint32_t) +
         entries_.size() * sizeof(PpfEntry) + blocks_.size() * sizeof(Block);
}

}  // namespace kg
