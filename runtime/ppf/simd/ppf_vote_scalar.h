#pragma once
// The voting kernels for the baseline target (PpfSimdLevel::kScalar): the
// reference every other variant is tested against, and the fallback on any
// CPU. Contracts: ppf_vote_kernels.h. Internal to kg::ppf.

#include <cstddef>
#include <cstdint>

#include "runtime/ppf/ppf_hash_table.h"
#include "runtime/ppf/simd/ppf_vote_kernels.h"

namespace kg::ppf_simd::scalar {

void PairFeatures(PairConstants c, const float* x, const float* y, const float* z, const float* nx,
                  const float* ny, const float* nz, int count, std::uint32_t* keys,
                  std::uint16_t* phis);
// PairFeatures plus the neighbouring keys.
void SpreadPairFeatures(PairConstants c, const float* x, const float* y, const float* z,
                        const float* nx, const float* ny, const float* nz, int count,
                        std::uint32_t* keys, std::uint16_t* phis, std::uint32_t* neighbours);
int FindHits(PpfHashTable::Index index, const std::uint32_t* keys, const std::uint16_t* phis,
             int count, PpfHashTable::Range* hits, std::uint16_t* hit_phis);
std::int64_t CastVotes(const PpfHashTable::Range* hits, const std::uint16_t* phis, int count,
                       const VoteLayout& v, std::uint32_t* acc, std::uint32_t* cells,
                       std::uint32_t* weights);
std::uint32_t FoldBanks(std::uint32_t* acc, int banks, std::size_t cells);

}  // namespace kg::ppf_simd::scalar
