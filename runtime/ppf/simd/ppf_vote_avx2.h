#pragma once
// The voting kernels for AVX2 and POPCNT (PpfSimdLevel::kAvx2, and all but
// CastVotes of kAvx512). ppf_vote_avx2.cc is compiled with -mavx2 -mpopcnt
// where the compiler has them, which defines KG_PPF_SIMD_AVX2 for kg::ppf;
// call only on a CPU with both (VoteKernelsFor checks). Contracts:
// ppf_vote_kernels.h. Internal to kg::ppf.

#if defined(KG_PPF_SIMD_AVX2)

#include <cstddef>
#include <cstdint>

#include "runtime/ppf/ppf_hash_table.h"
#include "runtime/ppf/simd/ppf_vote_kernels.h"

namespace kg::ppf_simd::avx2 {

// The scalar loop vectorised for AVX2 (8 pairs per instruction).
void PairFeatures(PairConstants c, const float* x, const float* y, const float* z, const float* nx,
                  const float* ny, const float* nz, int count, std::uint32_t* keys,
                  std::uint16_t* phis);
// PairFeatures plus the neighbouring keys.
void SpreadPairFeatures(PairConstants c, const float* x, const float* y, const float* z,
                        const float* nx, const float* ny, const float* nz, int count,
                        std::uint32_t* keys, std::uint16_t* phis, std::uint32_t* neighbours);
// The scalar loop with the popcnt instruction.
int FindHits(PpfHashTable::Index index, const std::uint32_t* keys, const std::uint16_t* phis,
             int count, PpfHashTable::Range* hits, std::uint16_t* hit_phis);
// kGroup entries per step.
std::int64_t CastVotes(const PpfHashTable::Range* hits, const std::uint16_t* phis, int count,
                       const VoteLayout& v, std::uint32_t* acc, std::uint32_t* cells,
                       std::uint32_t* weights);
// The scalar loop vectorised for AVX2.
std::uint32_t FoldBanks(std::uint32_t* acc, int banks, std::size_t cells);

}  // namespace kg::ppf_simd::avx2

#endif  // KG_PPF_SIMD_AVX2
