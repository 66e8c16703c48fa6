#pragma once
// The inner loops of PPF voting, one set per PpfSimdLevel (ppf_simd.h), and
// the one place that picks a set: VoteKernelsFor (defined in ppf_simd.cc,
// beside the CPU checks). Internal to kg::ppf.
//
// Each instruction set has its own header and source here
// (ppf_vote_scalar.*, ppf_vote_avx2.*, ppf_vote_avx512.*), compiled with
// that set's flags only where the compiler can target it
// (runtime/ppf/CMakeLists.txt); the scalar set is always there. The loops
// the variants share (compiled by each with its own flags) are in
// ppf_pair_loops.h and ppf_vote_loops.h. Every variant computes the same
// bits as the scalar one.

#include <cstddef>
#include <cstdint>

#include "runtime/ppf/ppf_hash_table.h"
#include "runtime/ppf/ppf_simd.h"

namespace kg {

// Forward-declared (ppf_feature.h): this header is compiled into the
// AVX-512 source, which must not include Eigen.
struct PpfQuantisation;
struct PpfReference;

namespace ppf_simd {

constexpr int kGroup = 8;       // entries turned into votes per step with AVX2
constexpr int kWideGroup = 16;  // the same with AVX-512
constexpr int kFlush = 2048;    // votes buffered before they are added to the accumulator
static_assert(PpfHashTable::kEntryPadding >= kWideGroup,
              "a group may read kWideGroup - 1 entries past a range");

// The reference surflet and the quantisation as plain floats, so that the
// batch feature loop has no aliasing questions and vectorises.
struct PairConstants {
  float px, py, pz, nx, ny, nz;        // reference point (metres) and unit normal, cloud frame
  float b1x, b1y, b1z, b2x, b2y, b2z;  // rows 1 and 2 of the reference's R_gS
  float inv_distance_step, angle_scale, max_distance_bins;
  float spread_margin;  // bins: see SpreadPairFeaturesFn (0: no neighbouring keys)
  int num_distance_bins, num_angle_bins, last_angle_bin;
};
// The constants of the pairs of `ref` (defined in ppf_feature.cc).
PairConstants MakePairConstants(const PpfReference& ref, const PpfQuantisation& q,
                                float spread_margin = 0.0f);

// How CastVotes turns an entry into an accumulator cell.
struct VoteLayout {
  std::uint32_t num_alpha;  // alpha bins per row
  int bank_mask;            // banks - 1 (banks: 1, 2 or 4)
  // (i & bank_mask) x cells: the bank of the vote at buffer position i.
  std::uint32_t bank_offset[32];
};

// Key and quantised planar angle of the pairs (reference, target i) for
// `count` targets stored as structure-of-arrays (each `count` floats):
// writes keys[i] and phis[i], bit for bit as ComputePairFeature.
using PairFeaturesFn = void(PairConstants c, const float* x, const float* y, const float* z,
                            const float* nx, const float* ny, const float* nz, int count,
                            std::uint32_t* keys, std::uint16_t* phis);

// PairFeaturesFn plus each pair's neighbouring key (after Vidal et al.
// 2018): of the four components (distance, three angles), the one whose
// value lies nearest to an edge of its bin is moved across that edge when
// it lies within c.spread_margin bins of it and a bin exists beyond;
// neighbours[i] is kInvalidPpfKey when no component is that close (or the
// pair has no key). A pair whose noise moved one component across an edge
// then still finds the model pairs of its noiseless key.
using SpreadPairFeaturesFn = void(PairConstants c, const float* x, const float* y, const float* z,
                                  const float* nx, const float* ny, const float* nz, int count,
                                  std::uint32_t* keys, std::uint16_t* phis,
                                  std::uint32_t* neighbours);

// PpfHashTable::FindHits over the table's lookup arrays.
using FindHitsFn = int(PpfHashTable::Index index, const std::uint32_t* keys,
                       const std::uint16_t* phis, int count, PpfHashTable::Range* hits,
                       std::uint16_t* hit_phis);

// Casts the votes of `count` hits (hits[h] voted with the scene planar
// angle phis[h]): entry e of a hit votes e.weight into cell
// e.row * num_alpha + bin(phi - e.phi) of the bank of its position in the
// vote sequence. The cells are computed into `cells` / `weights` (a group
// of entries at a time, reading into the table's padding; the surplus is
// overwritten by the next hit), which are added to the accumulator whenever
// kFlush votes are buffered, so that the loop that adds has no branches per
// hit. `cells` and `weights` hold kFlush + the largest range + kWideGroup.
// Returns the number of votes cast.
using CastVotesFn = std::int64_t(const PpfHashTable::Range* hits, const std::uint16_t* phis,
                                 int count, const VoteLayout& v, std::uint32_t* acc,
                                 std::uint32_t* cells, std::uint32_t* weights);

// Adds banks 1 .. banks - 1 of the accumulator (banks x cells) into bank 0
// and zeroes them; returns the largest count of bank 0.
using FoldBanksFn = std::uint32_t(std::uint32_t* acc, int banks, std::size_t cells);

// The kernels of one level.
struct VoteKernels {
  PairFeaturesFn* pair_features;
  SpreadPairFeaturesFn* spread_pair_features;
  FindHitsFn* find_hits;
  CastVotesFn* cast_votes;
  FoldBanksFn* fold_banks;
};

// The kernels of `level` (kAuto: the best this CPU runs). Throws
// kg::ArgumentError for a level this build or CPU does not support.
const VoteKernels& VoteKernelsFor(PpfSimdLevel level);

}  // namespace ppf_simd
}  // namespace kg
