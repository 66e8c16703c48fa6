#include "runtime/ppf/simd/ppf_vote_avx2.h"

#if !defined(__AVX2__) || !defined(__POPCNT__)
#error "ppf_vote_avx2.cc must be compiled with -mavx2 -mpopcnt (runtime/ppf/CMakeLists.txt)"
#endif

#include <immintrin.h>

#include <cstddef>

#include "runtime/ppf/simd/ppf_pair_loops.h"
#include "runtime/ppf/simd/ppf_vote_loops.h"

namespace kg::ppf_simd::avx2 {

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
  return FindHitsLoop<true>(index, keys, phis, count, hits, hit_phis);
}

std::int64_t CastVotes(const PpfHashTable::Range* hits, const std::uint16_t* phis, int count,
                       const VoteLayout& v, std::uint32_t* acc, std::uint32_t* cells,
                       std::uint32_t* weights) {
  static_assert(
      sizeof(PpfEntry) == 8 && offsetof(PpfEntry, phi) == 4 && offsetof(PpfEntry, weight) == 6,
      "CastVotes reads an entry as (row, phi | weight << 16)");
  const __m256i na = _mm256_set1_epi32(static_cast<int>(v.num_alpha));
  const __m256i low16 = _mm256_set1_epi32(0xFFFF);
  const __m256i deinterleave = _mm256_setr_epi32(0, 2, 4, 6, 1, 3, 5, 7);
  std::int64_t votes = 0;
  int n = 0;
  for (int h = 0; h < count; ++h) {
    const PpfEntry* e = hits[h].begin;
    const int size = static_cast<int>(hits[h].end - e);
    const __m256i phi_s = _mm256_set1_epi32(phis[h]);
    for (int k = 0; k < size; k += kGroup) {
      // Entries k .. k + 7 as (row, phi | weight << 16) words.
      const __m256i a = _mm256_permutevar8x32_epi32(
          _mm256_loadu_si256(reinterpret_cast<const __m256i*>(e + k)), deinterleave);
      const __m256i b = _mm256_permutevar8x32_epi32(
          _mm256_loadu_si256(reinterpret_cast<const __m256i*>(e + k + 4)), deinterleave);
      const __m256i rows = _mm256_permute2x128_si256(a, b, 0x20);
      const __m256i phi_weight = _mm256_permute2x128_si256(a, b, 0x31);
      const __m256i diff =
          _mm256_and_si256(_mm256_sub_epi32(phi_s, _mm256_and_si256(phi_weight, low16)), low16);
      const __m256i bin = _mm256_srli_epi32(_mm256_mullo_epi32(diff, na), 16);
      const __m256i bank = _mm256_loadu_si256(
          reinterpret_cast<const __m256i*>(v.bank_offset + ((n + k) & v.bank_mask)));
      const __m256i cell =
          _mm256_add_epi32(_mm256_add_epi32(_mm256_mullo_epi32(rows, na), bin), bank);
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(cells + n + k), cell);
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(weights + n + k),
                          _mm256_srli_epi32(phi_weight, 16));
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

}  // namespace kg::ppf_simd::avx2
