// The one place that knows which kernel variants exist and which this CPU
// runs: the levels of ppf_simd.h and VoteKernelsFor of
// simd/ppf_vote_kernels.h.

#include "runtime/ppf/ppf_simd.h"

#include "runtime/common/error.h"
#include "runtime/ppf/simd/ppf_vote_avx2.h"
#include "runtime/ppf/simd/ppf_vote_avx512.h"
#include "runtime/ppf/simd/ppf_vote_kernels.h"
#include "runtime/ppf/simd/ppf_vote_scalar.h"

namespace kg {
namespace {

// What this CPU runs of what this build compiled.
struct CpuSupport {
  bool avx2 = false;
  bool avx512 = false;
};

CpuSupport DetectCpu() {
  CpuSupport s;
#if defined(KG_PPF_SIMD_AVX2)
  __builtin_cpu_init();
  s.avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("popcnt");
#endif
#if defined(KG_PPF_SIMD_AVX512)
  s.avx512 = s.avx2 && __builtin_cpu_supports("avx512f");
#endif
  return s;
}

const CpuSupport& Cpu() {
  static const CpuSupport support = DetectCpu();
  return support;
}

// The kernels of each level.
constexpr ppf_simd::VoteKernels kScalarKernels = {
    ppf_simd::scalar::PairFeatures, ppf_simd::scalar::SpreadPairFeatures,
    ppf_simd::scalar::FindHits, ppf_simd::scalar::CastVotes, ppf_simd::scalar::FoldBanks};
#if defined(KG_PPF_SIMD_AVX2)
constexpr ppf_simd::VoteKernels kAvx2Kernels = {
    ppf_simd::avx2::PairFeatures, ppf_simd::avx2::SpreadPairFeatures, ppf_simd::avx2::FindHits,
    ppf_simd::avx2::CastVotes, ppf_simd::avx2::FoldBanks};
#endif
#if defined(KG_PPF_SIMD_AVX512)
constexpr ppf_simd::VoteKernels kAvx512Kernels = {
    ppf_simd::avx2::PairFeatures, ppf_simd::avx2::SpreadPairFeatures, ppf_simd::avx2::FindHits,
    ppf_simd::avx512::CastVotes, ppf_simd::avx2::FoldBanks};
#endif

}  // namespace

std::string_view ToString(PpfSimdLevel level) {
  switch (level) {
    case PpfSimdLevel::kAuto:
      return "auto";
    case PpfSimdLevel::kScalar:
      return "scalar";
    case PpfSimdLevel::kAvx2:
      return "avx2";
    case PpfSimdLevel::kAvx512:
      return "avx512";
  }
  return "unknown";
}

std::vector<PpfSimdLevel> SupportedPpfSimdLevels() {
  std::vector<PpfSimdLevel> levels = {PpfSimdLevel::kScalar};
  if (Cpu().avx2) levels.push_back(PpfSimdLevel::kAvx2);
  if (Cpu().avx512) levels.push_back(PpfSimdLevel::kAvx512);
  return levels;
}

bool IsPpfSimdLevelSupported(PpfSimdLevel level) {
  switch (level) {
    case PpfSimdLevel::kAuto:
    case PpfSimdLevel::kScalar:
      return true;
    case PpfSimdLevel::kAvx2:
      return Cpu().avx2;
    case PpfSimdLevel::kAvx512:
      return Cpu().avx512;
  }
  return false;
}

PpfSimdLevel ResolvePpfSimdLevel(PpfSimdLevel level) {
  if (level != PpfSimdLevel::kAuto) return level;
  if (Cpu().avx512) return PpfSimdLevel::kAvx512;
  if (Cpu().avx2) return PpfSimdLevel::kAvx2;
  return PpfSimdLevel::kScalar;
}

namespace ppf_simd {

const VoteKernels& VoteKernelsFor(PpfSimdLevel level) {
  KG_CHECK_ARG(IsPpfSimdLevelSupported(level), "simd level ", ToString(level),
               " is not supported by this build and CPU");
  switch (ResolvePpfSimdLevel(level)) {
#if defined(KG_PPF_SIMD_AVX2)
    case PpfSimdLevel::kAvx2:
      return kAvx2Kernels;
#endif
#if defined(KG_PPF_SIMD_AVX512)
    case PpfSimdLevel::kAvx512:
      return kAvx512Kernels;
#endif
    default:
      return kScalarKernels;
  }
}

}  // namespace ppf_simd
}  // namespace kg
