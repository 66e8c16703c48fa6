#include "runtime/ppf/simd/ppf_vote_avx512.h"

#if !defined(__AVX512F__)
#error "ppf_vote_avx512.cc must be compiled with -mavx512f (runtime/ppf/CMakeLists.txt)"
#endif

#include <immintrin.h>

#include <cstddef>

#include "runtime/ppf/simd/ppf_vote_loops.h"

namespace kg::ppf_simd::avx512 {

std::int64_t CastVotes(const PpfHashTable::Range* hits, const std::uint16_t* phis, int count,
                       const VoteLayout& v, std::uint32_t* acc, std::uint32_t* cells,
                       std::uint32_t* weights) {
  static_assert(
      sizeof(PpfEntry) == 8 && offsetof(PpfEntry, phi) == 4 && offsetof(PpfEntry, weight) == 6,
      "CastVotes reads an entry as (row, phi | weight << 16)");
  const __m512i na = _mm512_set1_epi32(static_cast<int>(v.num_alpha));
  const __m512i low16 = _mm512_set1_epi32(0xFFFF);
  const __m512i even = _mm512_setr_epi32(0, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20, 22, 24, 26, 28, 30);
  const __m512i odd = _mm512_setr_epi32(1, 3, 5, 7, 9, 11, 13, 15, 17, 19, 21, 23, 25, 27, 29, 31);
  std::int64_t votes = 0;
  int n = 0;
  for (int h = 0; h < count; ++h) {
    const PpfEntry* e = hits[h].begin;
    const int size = static_cast<int>(hits[h].end - e);
    const __m512i phi_s = _mm512_set1_epi32(phis[h]);
    int k = 0;
    do {
      // Entries k .. k + 15 as (row, phi | weight << 16) words.
      const __m512i a = _mm512_loadu_si512(e + k);
      const __m512i b = _mm512_loadu_si512(e + k + 8);
      const __m512i rows = _mm512_permutex2var_epi32(a, even, b);
      const __m512i phi_weight = _mm512_permutex2var_epi32(a, odd, b);
      const __m512i diff =
          _mm512_and_si512(_mm512_sub_epi32(phi_s, _mm512_and_si512(phi_weight, low16)), low16);
      const __m512i bin = _mm512_maskz_srli_epi32(0xFFFF, _mm512_mullo_epi32(diff, na), 16);
      const __m512i bank = _mm512_loadu_si512(v.bank_offset + ((n + k) & v.bank_mask));
      const __m512i cell =
          _mm512_add_epi32(_mm512_add_epi32(_mm512_mullo_epi32(rows, na), bin), bank);
      _mm512_storeu_si512(cells + n + k, cell);
      _mm512_storeu_si512(weights + n + k, _mm512_maskz_srli_epi32(0xFFFF, phi_weight, 16));
      k += kWideGroup;
    } while (k < size);
    n += size;
    if (n >= kFlush) Flush(cells, weights, acc, n, votes);
  }
  Flush(cells, weights, acc, n, votes);
  return votes;
}

}  // namespace kg::ppf_simd::avx512
