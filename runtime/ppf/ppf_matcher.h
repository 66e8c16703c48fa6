#pragma once
// Voting of Drost et al. with the paper's weights: reference points
// Rs (a fraction of the scene surflets S) are paired with every scene
// surflet within the model's pair range (a neighbour grid with cells of that
// size finds them), each pair's key is looked up in the model's hash table,
// and every matched model pair votes its weight into an accumulator over
// (model reference row, alpha bin). Each reference point's accumulator
// peaks become pose hypotheses X_SO.
//
// The accumulator and all buffers live in a PpfVoteWorkspace that grows to
// the largest model and scene seen and is reused: the voting loop does not
// allocate.

#include <cstdint>
#include <string>
#include <vector>

#include "runtime/ppf/pose_clustering.h"
#include "runtime/ppf/ppf_model.h"
#include "runtime/ppf/ppf_simd.h"
#include "runtime/ppf/scene_surflets.h"

namespace kg {

struct PpfVoteOptions {
  double reference_fraction = 0.05;  // |Rs| / |S| (the paper: 5%)
  int min_references = 20;           // but at least this many (all points when |S| is smaller)
  int max_references = 175;          // and at most this many (0: no cap): beyond |S| = 3500 the
                                     // votes of more references bought no recognition in `kgrasp
                                     // bench ppf` (1x-3x noise, |S| = 5000 sweep) and cost time
  int peaks_per_reference = 1;       // hypotheses per reference point (1: Drost's single peak)
  double peak_ratio = 0.8;           // further peaks must reach this fraction of the best one
  std::uint32_t seed = 1;            // choice of the reference points
  PpfSimdLevel simd = PpfSimdLevel::kAuto;  // kernel variant (same votes at every level; kAuto: the
                                            // best this CPU runs, see ppf_simd.h)
  int threads = 1;  // threads sharing the reference points (this one included); the hypotheses
                    // do not depend on it
  // Robustness to noise (after Vidal et al. 2018 and Hinterstoisser et al.
  // 2016), both off at their zero values:
  double spread_margin = 0.0;  // bins, in [0, 0.5]: a scene pair also looks up its neighbouring
                               // key (ppf_feature.h) when a component lies this close to an edge
  bool spread_alpha = false;   // peaks on the accumulator smoothed over alpha by (1, 2, 1): a
                               // vote counts in the neighbouring alpha bins as well
  bool IsValid(std::string* error) const;  // false also for a level this CPU does not run
};

// What one vote did (counts, not times).
struct PpfVoteStats {
  int scene_points = 0;      // |S|
  int reference_points = 0;  // |Rs|
  std::int64_t pairs = 0;    // scene pairs formed (reference x neighbour-grid candidates)
  std::int64_t hits = 0;     // scene pairs whose key the model holds
  std::int64_t matches = 0;  // model entries visited (votes cast), neighbouring keys' included
  std::int64_t neighbour_lookups = 0;  // scene pairs that also looked up a neighbouring key
};

// The buffers of one thread's share of the reference points.
struct PpfVoteScratch {
  std::vector<std::uint32_t> keys;            // (N) pair keys of the current reference
  std::vector<std::uint16_t> phis;            // (N) pair planar angles of the current reference
  std::vector<std::uint32_t> neighbour_keys;  // (N) their neighbouring keys (spread_margin > 0)
  std::vector<PpfHashTable::Range> hits;      // (chunk) table entries of the chunk's hits
  std::vector<std::uint16_t> hit_phis;        // (chunk) their scene planar angles
  std::vector<std::uint32_t> vote_cells;      // (buffer) accumulator cells of the votes being cast
  std::vector<std::uint32_t> vote_weights;    // (buffer) their weights
  std::vector<std::uint32_t> accumulator;  // (banks x rows x alpha bins), zero between references
  std::vector<std::uint32_t> smoothed;     // (rows x alpha bins) the accumulator smoothed over
                                           // alpha (spread_alpha)
  std::vector<std::uint32_t> peaks;        // cells of the current reference's extra peaks
  std::vector<PoseHypothesis> hypotheses;  // this share's hypotheses (helper threads)
  PpfVoteStats stats;                      // this share's counts
};

// Reusable buffers of VotePoses (never shrunk).
struct PpfVoteWorkspace {
  std::vector<float> x, y, z, nx, ny, nz;  // (N) scene surflets sorted by grid cell
  std::vector<int> cell_start;             // (cells + 1) first sorted point of each cell
  std::vector<int> cell_of;                // (N) cell of each scene surflet (input order)
  std::vector<int> references;             // (|Rs|) sorted positions of the reference points
  std::vector<PpfVoteScratch> scratch;     // (threads) per-thread buffers
};

// Appends hypotheses (object pose in the frame of `scene`) to `out` and
// returns the counts. Throws kg::ArgumentError for invalid options.
PpfVoteStats VotePoses(const PpfModel& model, const SceneSurflets& scene,
                       const PpfVoteOptions& options, PpfVoteWorkspace& ws,
                       std::vector<PoseHypothesis>* out);

}  // namespace kg
