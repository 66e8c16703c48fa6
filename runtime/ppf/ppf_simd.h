#pragma once
// Which instruction-set variant of the voting kernels runs: the batch pair
// features, the batch hash-table lookup, the vote casting and the folding of
// the accumulator banks (runtime/ppf/simd/, one header and source per
// variant). Every variant computes the same bits (integer arithmetic; float
// without contraction), so a level changes the speed only. kAuto picks the
// best level this build compiled and this CPU runs; tests run each in turn.

#include <string_view>
#include <vector>

namespace kg {

enum class PpfSimdLevel {
  kAuto,    // the best supported level (the last of SupportedPpfSimdLevels())
  kScalar,  // the baseline target (x86-64: SSE2, software popcount); always supported
  kAvx2,    // AVX2 and POPCNT: 8 pair features and 8 votes per step, hardware popcount
  kAvx512,  // kAvx2 with AVX-512F vote casting (16 votes per step)
};
std::string_view ToString(PpfSimdLevel level);

// The levels (not kAuto) this build compiled and this CPU runs, kScalar
// first, best last.
std::vector<PpfSimdLevel> SupportedPpfSimdLevels();
// True for kAuto and the levels SupportedPpfSimdLevels() lists.
bool IsPpfSimdLevelSupported(PpfSimdLevel level);
// `level`, with kAuto replaced by the best supported level.
PpfSimdLevel ResolvePpfSimdLevel(PpfSimdLevel level);

}  // namespace kg
