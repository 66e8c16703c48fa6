#pragma once
// The AVX-512F vote casting of PpfSimdLevel::kAvx512 (its other kernels are
// those of ppf_vote_avx2.h). ppf_vote_avx512.cc is compiled with -mavx512f
// where the compiler has it, which defines KG_PPF_SIMD_AVX512 for kg::ppf;
// call only on a CPU with AVX-512F (VoteKernelsFor checks). Contract:
// ppf_vote_kernels.h. Internal to kg::ppf.

#if defined(KG_PPF_SIMD_AVX512)

#include <cstdint>

#include "runtime/ppf/ppf_hash_table.h"
#include "runtime/ppf/simd/ppf_vote_kernels.h"

namespace kg::ppf_simd::avx512 {

// kWideGroup entries per step (the first group of a hit without a loop
// test: most ranges of a symmetry-pruned model fit in one).
std::int64_t CastVotes(const PpfHashTable::Range* hits, const std::uint16_t* phis, int count,
                       const VoteLayout& v, std::uint32_t* acc, std::uint32_t* cells,
                       std::uint32_t* weights);

}  // namespace kg::ppf_simd::avx512

#endif  // KG_PPF_SIMD_AVX512
