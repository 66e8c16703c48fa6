#pragma once
// The lookup, flush and fold loops the kernel variants share, each compiled
// by every variant's source with that variant's flags (the compiler
// vectorises them for the target). Internal to kg::ppf.
//
// Everything here is always inlined: a function of this header compiled in
// an -mavx2 source must leave no out-of-line copy that the linker could
// pick for the baseline code.

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "runtime/ppf/ppf_hash_table.h"
#include "runtime/ppf/simd/ppf_vote_kernels.h"

namespace kg::ppf_simd {

// FindHitsFn. Each key is looked up branch-free and every range is
// written, but only hits advance the output. (A first pass prefetching the
// blocks was slower: they are in L2, and the loop has no dependency between
// keys.)
template <bool kHardwarePopCount>
__attribute__((always_inline)) inline int FindHitsLoop(const PpfHashTable::Index& index,
                                                       const std::uint32_t* keys,
                                                       const std::uint16_t* phis, int count,
                                                       PpfHashTable::Range* hits,
                                                       std::uint16_t* hit_phis) {
  int found = 0;
  for (int i = 0; i < count; ++i) {
    const PpfHashTable::Range hit = index.Find<kHardwarePopCount>(keys[i]);
    __builtin_prefetch(hit.begin);
    hits[found] = hit;
    hit_phis[found] = phis[i];
    found += hit.begin == hit.end ? 0 : 1;
  }
  return found;
}

// Adds the n buffered votes to the accumulator, counts them into `votes`
// and empties the buffer.
__attribute__((always_inline)) inline void Flush(const std::uint32_t* cells,
                                                 const std::uint32_t* weights, std::uint32_t* acc,
                                                 int& n, std::int64_t& votes) {
#pragma GCC unroll 8
  for (int i = 0; i < n; ++i) acc[cells[i]] += weights[i];
  votes += n;
  n = 0;
}

// FoldBanksFn. Vectorises (integer arithmetic: every variant gives the
// same result).
__attribute__((always_inline)) inline std::uint32_t FoldBanksLoop(std::uint32_t* __restrict acc,
                                                                  int banks, std::size_t cells) {
  for (int b = 1; b < banks; ++b) {
    std::uint32_t* __restrict const bank = acc + b * cells;
    for (std::size_t c = 0; c < cells; ++c) acc[c] += bank[c];
    std::memset(bank, 0, cells * sizeof(std::uint32_t));
  }
  std::uint32_t best = 0;
  for (std::size_t c = 0; c < cells; ++c) best = acc[c] > best ? acc[c] : best;
  return best;
}

}  // namespace kg::ppf_simd
