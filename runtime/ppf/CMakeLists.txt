# PPF pose detection (Drost et al. 2010 with the paper's symmetry extension):
# model value type and bundle reader, hash table, matcher, clustering, ICP.
#
# The voting kernels (simd/): the scalar variant always; the AVX2 and
# AVX-512 variants where the compiler can target them, each source compiled
# with its own instruction-set flags (nothing else is), and picked at run
# time by ppf_simd.cc for the CPU.
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_FLAGS "-mavx2 -mpopcnt")
check_cxx_source_compiles("
#include <immintrin.h>
int main() {
  __builtin_cpu_init();
  return __builtin_cpu_supports(\"avx2\") + __builtin_popcountll(7) +
         _mm256_extract_epi32(_mm256_set1_epi32(1), 0);
}" KG_PPF_CAN_AVX2)
set(CMAKE_REQUIRED_FLAGS "-mavx512f")
check_cxx_source_compiles("
#include <immintrin.h>
int main() {
  return __builtin_cpu_supports(\"avx512f\") + _mm512_reduce_add_epi32(_mm512_set1_epi32(1));
}" KG_PPF_CAN_AVX512)
unset(CMAKE_REQUIRED_FLAGS)

set(_kg_ppf_simd simd/ppf_vote_scalar.cc)
set(_kg_ppf_simd_definitions "")
if(KG_PPF_CAN_AVX2)
  list(APPEND _kg_ppf_simd simd/ppf_vote_avx2.cc)
  list(APPEND _kg_ppf_simd_definitions KG_PPF_SIMD_AVX2)
  set_source_files_properties(simd/ppf_vote_avx2.cc PROPERTIES COMPILE_OPTIONS "-mavx2;-mpopcnt")
  # The AVX-512 level uses the AVX2 kernels but for the vote casting.
  if(KG_PPF_CAN_AVX512)
    list(APPEND _kg_ppf_simd simd/ppf_vote_avx512.cc)
    list(APPEND _kg_ppf_simd_definitions KG_PPF_SIMD_AVX512)
    set_source_files_properties(simd/ppf_vote_avx512.cc PROPERTIES COMPILE_OPTIONS "-mavx512f")
  endif()
endif()

kg_add_library(NAME ppf
  SOURCES ppf_feature.cc ppf_hash_table.cc ppf_model.cc ppf_model_io.cc kd_tree.cc scene_surflets.cc
          ppf_matcher.cc pose_clustering.cc point_to_plane_icp.cc detector.cc ppf_simd.cc ${_kg_ppf_simd}
  PUBLIC_DEPS kg::geometry kg::bundle Eigen3::Eigen
  PRIVATE_DEPS kg::common)
target_compile_definitions(kg_ppf PRIVATE ${_kg_ppf_simd_definitions})
# The batch feature loop (simd/) vectorises only when sqrt need not set
# errno and floating-point operations may be executed speculatively
# (neither changes any result).
target_compile_options(kg_ppf PRIVATE -fno-math-errno -fno-trapping-math)
