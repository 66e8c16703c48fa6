#include "runtime/ppf/simd/ppf_vote_scalar.h"

#include "runtime/ppf/simd/ppf_pair_loops.h"
#include "runtime/ppf/simd/ppf_vote_loops.h"

namespace kg::ppf_simd::scalar {

void PairFeatures(PairConstants c, const float* __restrict x, const float* __restrict y,
                  const float* __restrict z, const float* __restrict nx, const float* __restrict ny,
                  const float* __restrict nz, int count, std::uint32_t* __restrict keys,
                  std::uint16_t* __restrict phis) {
  PairFeaturesLoop(c, x, y, z, nx, ny, nz, count, keys, phis);
}

void SpreadPairFeatures(PairConstants c, const float* __restrict x, const float* __restrict y,
                        const float* __restrict z, const float* __restrict nx,
                        const float* __restrict ny, const float* __restrict nz, int count,
                        std::uint32_t* __restrict keys, std::uint16_t* __restrict phis,
                        std::uint32_t* __restrict neighbours) {
  SpreadPairFeaturesLoop(c, x, y, z, nx, ny, nz, count, keys, phis, neighbours);
}

int FindHits(PpfHashTable::Index index, const std::uint32_t* keys, const std::uint16_t* phis,
             int count, PpfHashTable::Range* hits, std::uint16_t* hit_phis) {
  return FindHitsLoop<false>(index, keys, phis, count, hits, hit_phis);
}

// One entry at a time.
std::int64_t CastVotes(const PpfHashTable::Range* hits, const std::uint16_t* phis, int count,
                       const VoteLayout& v, std::uint32_t* acc, std::uint32_t* cells,
                       std::uint32_t* weights) {
  std::int64_t votes = 0;
  int n = 0;
  for (int h = 0; h < count; ++h) {
    const PpfEntry* e = hits[h].begin;
    const int size = static_cast<int>(hits[h].end - e);
    const std::uint32_t phi_s = phis[h];
    for (int k = 0; k < size; ++k) {
      const std::uint32_t diff = (phi_s - e[k].phi) & 0xFFFFu;
      cells[n + k] = e[k].row * v.num_alpha + ((diff * v.num_alpha) >> 16) +
                     v.bank_offset[(n + k) & v.bank_mask];
      weights[n + k] = e[k].weight;
    }
    n += size;
    if (n >= kFlush) Flush(cells, weights, acc, n, votes);
  }
  Flush(cells, weights, acc, n, votes);
  return votes;
}

std::uint32_t FoldBanks(std::uint32_t* __restrict acc, int banks, std::size_t cells) {
  return FoldBanksLoop(acc, banks, cells);
}

}  // namespace kg::ppf_simd::scalar
