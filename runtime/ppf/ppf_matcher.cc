#include "runtime/ppf/ppf_matcher.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <random>
#include <sstream>
#include <thread>

#include "runtime/common/error.h"
#include "runtime/ppf/simd/ppf_vote_kernels.h"

namespace kg {

bool PpfVoteOptions::IsValid(std::string* error) const {
  std::ostringstream why;
  if (!(reference_fraction > 0) || reference_fraction > 1) {
    why << "reference_fraction must be in (0, 1], got " << reference_fraction;
  } else if (min_references < 1) {
    why << "min_references must be >= 1, got " << min_references;
  } else if (max_references != 0 && max_references < min_references) {
    why << "max_references must be 0 or >= min_references = " << min_references << ", got "
        << max_references;
  } else if (peaks_per_reference < 1 || peaks_per_reference > 16) {
    why << "peaks_per_reference must be in [1, 16], got " << peaks_per_reference;
  } else if (!(peak_ratio > 0) || peak_ratio > 1) {
    why << "peak_ratio must be in (0, 1], got " << peak_ratio;
  } else if (!(spread_margin >= 0) || spread_margin > 0.5) {
    why << "spread_margin must be in [0, 0.5] bins, got " << spread_margin;
  } else if (threads < 1 || threads > 64) {
    why << "threads must be in [1, 64], got " << threads;
  } else if (!IsPpfSimdLevelSupported(simd)) {
    why << "simd level " << ToString(simd) << " is not supported by this build and CPU";
  }
  if (why.tellp() == 0) return true;
  if (error) *error = why.str();
  return false;
}

namespace {

constexpr int kChunk = 128;  // targets looked up (and prefetched) before their votes are cast
constexpr std::size_t kBankBytes = 40960;  // accumulator copies must fit the L1 data cache together

// Neighbour grid over the scene with cells of the model's pair range.
struct Grid {
  Eigen::Vector3f lo;
  float inv_cell = 0;
  int dims[3] = {1, 1, 1};
  int Coord(float v, float lo_v, int axis) const {
    const int c = static_cast<int>((v - lo_v) * inv_cell);
    return std::clamp(c, 0, dims[axis] - 1);
  }
};

Grid SortIntoGrid(const SceneSurflets& scene, float cell, PpfVoteWorkspace& ws) {
  const int n = scene.size();
  Grid g;
  Eigen::Vector3f lo = scene.point(0), hi = lo;
  for (int i = 1; i < n; ++i) {
    lo = lo.cwiseMin(scene.point(i));
    hi = hi.cwiseMax(scene.point(i));
  }
  const Eigen::Vector3f ext = hi - lo;
  // Keep the grid at most ~2^21 cells even for a scene with far outliers.
  while (true) {
    double cells = 1;
    for (int a = 0; a < 3; ++a) cells *= std::floor(ext[a] / cell) + 1;
    if (cells <= (1 << 21)) break;
    cell *= 1.5f;
  }
  g.lo = lo;
  g.inv_cell = 1.0f / cell;
  for (int a = 0; a < 3; ++a) g.dims[a] = static_cast<int>(std::floor(ext[a] / cell)) + 1;
  const int num_cells = g.dims[0] * g.dims[1] * g.dims[2];
  ws.cell_start.assign(num_cells + 1, 0);
  ws.cell_of.resize(n);
  for (int i = 0; i < n; ++i) {
    const int cx = g.Coord(scene.x[i], lo.x(), 0), cy = g.Coord(scene.y[i], lo.y(), 1);
    const int cz = g.Coord(scene.z[i], lo.z(), 2);
    ws.cell_of[i] = (cz * g.dims[1] + cy) * g.dims[0] + cx;
    ++ws.cell_start[ws.cell_of[i] + 1];
  }
  for (int c = 0; c < num_cells; ++c) ws.cell_start[c + 1] += ws.cell_start[c];
  for (auto* v : {&ws.x, &ws.y, &ws.z, &ws.nx, &ws.ny, &ws.nz}) v->resize(n);
  // Scatter in input order; cell_start[c] is advanced while filling, then restored.
  for (int i = 0; i < n; ++i) {
    const int pos = ws.cell_start[ws.cell_of[i]]++;
    ws.x[pos] = scene.x[i], ws.y[pos] = scene.y[i], ws.z[pos] = scene.z[i];
    ws.nx[pos] = scene.nx[i], ws.ny[pos] = scene.ny[i], ws.nz[pos] = scene.nz[i];
  }
  for (int c = num_cells; c > 0; --c) ws.cell_start[c] = ws.cell_start[c - 1];
  ws.cell_start[0] = 0;
  return g;
}

Pose PoseFromVote(const PpfModel& model, const PpfReference& ref, int row, double alpha) {
  const double c = std::cos(alpha), s = std::sin(alpha);
  Eigen::Matrix3d Rx;
  Rx << 1, 0, 0, 0, c, -s, 0, s, c;
  const Eigen::Matrix3d R_SO =
      ref.R_gS.cast<double>().transpose() * Rx * model.row_R_gO(row).cast<double>();
  const Eigen::Vector3d t = ref.p.cast<double>() - R_SO * model.row_p_O(row).cast<double>();
  return MakePose(R_SO, t);
}

// Sub-bin alpha of the peak at `bin` by a parabola through its neighbours.
double PeakAlpha(const std::uint32_t* row_cells, int bin, int num_bins) {
  const double v0 = row_cells[bin];
  const double vm = row_cells[(bin + num_bins - 1) % num_bins];
  const double vp = row_cells[(bin + 1) % num_bins];
  const double den = vm - 2.0 * v0 + vp;
  const double offset = den < 0 ? std::clamp(0.5 * (vm - vp) / den, -0.5, 0.5) : 0.0;
  return (bin + 0.5 + offset) * 2.0 * M_PI / num_bins;
}

// out[row, b] = acc[row, b - 1] + 2 acc[row, b] + acc[row, b + 1], alpha
// bins circular; returns the largest.
std::uint32_t SmoothOverAlpha(const std::uint32_t* acc, int rows, int num_alpha,
                              std::uint32_t* out) {
  std::uint32_t best = 0;
  for (int r = 0; r < rows; ++r) {
    const std::uint32_t* a = acc + static_cast<std::size_t>(r) * num_alpha;
    std::uint32_t* o = out + static_cast<std::size_t>(r) * num_alpha;
    for (int b = 0; b < num_alpha; ++b) {
      const int lo = b == 0 ? num_alpha - 1 : b - 1, hi = b + 1 == num_alpha ? 0 : b + 1;
      o[b] = a[lo] + 2 * a[b] + a[hi];
      best = std::max(best, o[b]);
    }
  }
  return best;
}

// Everything the reference loop reads, shared by the threads.
struct VoteContext {
  const PpfModel* model;
  const PpfVoteOptions* options;
  const PpfVoteWorkspace* ws;
  Grid grid;
  const ppf_simd::VoteKernels* kernels;
  ppf_simd::VoteLayout layout;
  PpfHashTable::Index index;
  std::size_t cells = 0;  // rows x alpha bins
  int banks = 1;
  std::size_t buffer = 0;  // vote buffer entries
};

// Votes of the reference points ws.references[begin, end) into `sc`
// (hypotheses appended to *out, counts added to sc.stats).
void VoteReferences(const VoteContext& c, int begin, int end, PpfVoteScratch& sc,
                    std::vector<PoseHypothesis>* out) {
  const PpfModel& model = *c.model;
  const PpfVoteWorkspace& ws = *c.ws;
  const Grid& g = c.grid;
  const PpfQuantisation& q = model.quantisation();
  const int n = static_cast<int>(ws.x.size());
  const int num_alpha = q.num_alpha_bins;
  const std::size_t cells = c.cells;
  if (sc.accumulator.size() < c.banks * cells) sc.accumulator.assign(c.banks * cells, 0);
  const bool spread = c.options->spread_margin > 0;
  sc.keys.resize(n);
  sc.phis.resize(n);
  if (spread) sc.neighbour_keys.resize(n);
  if (c.options->spread_alpha) sc.smoothed.resize(cells);
  sc.hits.resize(kChunk);
  sc.hit_phis.resize(kChunk);
  if (sc.vote_cells.size() < c.buffer) {
    sc.vote_cells.resize(c.buffer);
    sc.vote_weights.resize(c.buffer);
  }
  std::uint32_t* const acc = sc.accumulator.data();
  const ppf_simd::VoteKernels& kernels = *c.kernels;
  PpfVoteStats& stats = sc.stats;
  for (int k = begin; k < end; ++k) {
    const int r = ws.references[k];
    const PpfReference ref = MakeReference(Eigen::Vector3f(ws.x[r], ws.y[r], ws.z[r]),
                                           Eigen::Vector3f(ws.nx[r], ws.ny[r], ws.nz[r]));
    const ppf_simd::PairConstants pair =
        ppf_simd::MakePairConstants(ref, q, static_cast<float>(c.options->spread_margin));
    const int cx = g.Coord(ws.x[r], g.lo.x(), 0), cy = g.Coord(ws.y[r], g.lo.y(), 1);
    const int cz = g.Coord(ws.z[r], g.lo.z(), 2);
    const int x0 = std::max(cx - 1, 0), x1 = std::min(cx + 1, g.dims[0] - 1);
    for (int zz = std::max(cz - 1, 0); zz <= std::min(cz + 1, g.dims[2] - 1); ++zz) {
      for (int yy = std::max(cy - 1, 0); yy <= std::min(cy + 1, g.dims[1] - 1); ++yy) {
        const int row_cell = (zz * g.dims[1] + yy) * g.dims[0];
        const int first = ws.cell_start[row_cell + x0], last = ws.cell_start[row_cell + x1 + 1];
        if (first == last) continue;
        if (spread) {
          kernels.spread_pair_features(pair, &ws.x[first], &ws.y[first], &ws.z[first],
                                       &ws.nx[first], &ws.ny[first], &ws.nz[first], last - first,
                                       &sc.keys[first], &sc.phis[first], &sc.neighbour_keys[first]);
        } else {
          kernels.pair_features(pair, &ws.x[first], &ws.y[first], &ws.z[first], &ws.nx[first],
                                &ws.ny[first], &ws.nz[first], last - first, &sc.keys[first],
                                &sc.phis[first]);
        }
        stats.pairs += last - first;
        // In chunks: look every key up and prefetch its entries, then vote,
        // so that the entry loads (the table exceeds the caches) overlap.
        // Only the hits are kept (written unconditionally, counted
        // branch-free: most keys of a noisy scene are absent). The
        // neighbouring keys vote the same way, with the pairs' planar angles.
        for (const std::vector<std::uint32_t>* keys : {&sc.keys, &sc.neighbour_keys}) {
          if (keys == &sc.neighbour_keys && !spread) break;
          for (int chunk = first; chunk < last; chunk += kChunk) {
            const int stop = std::min(last, chunk + kChunk);
            const int found = kernels.find_hits(c.index, &(*keys)[chunk], &sc.phis[chunk],
                                                stop - chunk, sc.hits.data(), sc.hit_phis.data());
            stats.hits += found;
            stats.matches += kernels.cast_votes(sc.hits.data(), sc.hit_phis.data(), found, c.layout,
                                                acc, sc.vote_cells.data(), sc.vote_weights.data());
          }
        }
        if (spread) {
          for (int i = first; i < last; ++i)
            stats.neighbour_lookups += sc.neighbour_keys[i] != kInvalidPpfKey ? 1 : 0;
        }
      }
    }
    // Fold the banks, find the peak(s), clear for the next reference. The
    // peak is the first cell holding the largest count (of the smoothed
    // accumulator with spread_alpha).
    std::uint32_t best = kernels.fold_banks(acc, c.banks, cells);
    const std::uint32_t* votes = acc;
    if (c.options->spread_alpha && best > 0) {
      best = SmoothOverAlpha(acc, model.num_rows(), num_alpha, sc.smoothed.data());
      votes = sc.smoothed.data();
    }
    const std::size_t best_cell =
        best > 0 ? static_cast<std::size_t>(std::find(votes, votes + cells, best) - votes) : 0;
    if (best > 0) {
      sc.peaks.clear();
      sc.peaks.push_back(static_cast<std::uint32_t>(best_cell));
      if (c.options->peaks_per_reference > 1) {
        const double threshold = c.options->peak_ratio * best;
        for (std::size_t cell = 0; cell < cells; ++cell) {
          if (cell != best_cell && votes[cell] >= threshold)
            sc.peaks.push_back(static_cast<std::uint32_t>(cell));
        }
        const std::size_t kept =
            std::min<std::size_t>(sc.peaks.size(), c.options->peaks_per_reference);
        std::partial_sort(sc.peaks.begin() + 1, sc.peaks.begin() + kept, sc.peaks.end(),
                          [&](std::uint32_t a, std::uint32_t b) { return votes[a] > votes[b]; });
        sc.peaks.resize(kept);
      }
      for (std::uint32_t cell : sc.peaks) {
        const int row = static_cast<int>(cell / num_alpha),
                  bin = static_cast<int>(cell % num_alpha);
        const double alpha =
            PeakAlpha(votes + static_cast<std::size_t>(row) * num_alpha, bin, num_alpha);
        out->push_back(
            PoseHypothesis{PoseFromVote(model, ref, row, alpha), static_cast<double>(votes[cell])});
      }
    }
    std::fill(acc, acc + cells, 0u);
  }
}

}  // namespace

PpfVoteStats VotePoses(const PpfModel& model, const SceneSurflets& scene,
                       const PpfVoteOptions& options, PpfVoteWorkspace& ws,
                       std::vector<PoseHypothesis>* out) {
  std::string why;
  KG_CHECK_ARG(options.IsValid(&why), "options: ", why);
  KG_CHECK_ARG(out != nullptr, "out must not be null");
  PpfVoteStats stats;
  const int n = scene.size();
  stats.scene_points = n;
  if (n < 2) return stats;
  const PpfQuantisation& q = model.quantisation();
  const float range = q.distance_step * static_cast<float>(q.num_distance_bins);
  const Grid g = SortIntoGrid(scene, range, ws);

  // Reference points: a seeded random subset of the sorted positions.
  int wanted = std::max(options.min_references,
                        static_cast<int>(std::lround(options.reference_fraction * n)));
  if (options.max_references > 0) wanted = std::min(wanted, options.max_references);
  const int num_refs = std::min(n, wanted);
  ws.references.resize(n);
  for (int i = 0; i < n; ++i) ws.references[i] = i;
  std::mt19937 rng(options.seed);
  for (int i = 0; i < num_refs; ++i) {
    std::uniform_int_distribution<int> pick(i, n - 1);
    std::swap(ws.references[i], ws.references[pick(rng)]);
  }
  ws.references.resize(num_refs);
  std::sort(ws.references.begin(), ws.references.end());
  stats.reference_points = num_refs;

  VoteContext c;
  c.model = &model;
  c.options = &options;
  c.ws = &ws;
  c.grid = g;
  c.cells = static_cast<std::size_t>(model.num_rows()) * q.num_alpha_bins;
  // A small accumulator (symmetric models: a few dozen rows) takes many
  // votes per cell, and increments of one cell in quick succession stall on
  // each other: consecutive targets then vote into different copies (banks),
  // summed before the peak search. Large accumulators use one bank.
  const std::size_t bytes = c.cells * sizeof(std::uint32_t);
  c.banks = bytes * 4 <= kBankBytes ? 4 : (bytes * 2 <= kBankBytes ? 2 : 1);
  const PpfHashTable& table = model.table();
  c.index = table.index();
  // The kernels are picked once (and the pair constants once per reference):
  // the loops call those of ComputePairFeatures and
  // PpfHashTable::FindHits directly.
  c.kernels = &ppf_simd::VoteKernelsFor(options.simd);
  c.layout.num_alpha = static_cast<std::uint32_t>(q.num_alpha_bins);
  c.layout.bank_mask = c.banks - 1;
  for (int i = 0; i < 32; ++i)
    c.layout.bank_offset[i] = static_cast<std::uint32_t>((i & (c.banks - 1)) * c.cells);
  c.buffer = ppf_simd::kFlush + table.largest_range() + ppf_simd::kWideGroup;

  // Contiguous shares of the references, one per thread; the helpers'
  // hypotheses follow this thread's in reference order.
  const int threads = std::min(options.threads, std::max(1, num_refs / 8));
  if (static_cast<int>(ws.scratch.size()) < threads) ws.scratch.resize(threads);
  for (int t = 0; t < threads; ++t) {
    ws.scratch[t].stats = PpfVoteStats{};
    ws.scratch[t].hypotheses.clear();
  }
  const auto share = [&](int t) {
    return static_cast<int>(static_cast<long>(num_refs) * t / threads);
  };
  std::vector<std::thread> helpers;
  for (int t = 1; t < threads; ++t) {
    helpers.emplace_back([&, t] {
      VoteReferences(c, share(t), share(t + 1), ws.scratch[t], &ws.scratch[t].hypotheses);
    });
  }
  VoteReferences(c, 0, share(1), ws.scratch[0], out);
  for (std::thread& h : helpers) h.join();
  for (int t = 0; t < threads; ++t) {
    const PpfVoteStats& s = ws.scratch[t].stats;
    stats.pairs += s.pairs;
    stats.hits += s.hits;
    stats.matches += s.matches;
    stats.neighbour_lookups += s.neighbour_lookups;
    if (t > 0)
      out->insert(out->end(), ws.scratch[t].hypotheses.begin(), ws.scratch[t].hypotheses.end());
  }
  return stats;
}

}  // namespace kg
