#pragma once
// Preparation of raw kinesthetic recordings before learning, demo by demo:
//   1. glitches: a step whose displacement is far larger than the recorded
//      velocities (or, without velocity columns, than the neighbouring steps)
//      allow. A sample that jumps away and back is a spike: it is replaced by
//      the cubic Hermite between its neighbours. A jump that stays is taken as
//      samples lost by the recorder (the clock kept running at the nominal
//      rate): the gap is refilled by the cubic Hermite between the samples on
//      either side, over the time the recorded speeds need to cover it, and
//      the later samples are shifted by that time. A jump larger than the
//      demo's whole extent is not a recording glitch: InputError names the
//      line;
//   2. smoothing: Savitzky-Golay (local quadratic, non-uniform times) of the
//      positions, optional;
//   3. velocities derived from the (repaired, smoothed) positions when the
//      file has none;
//   4. trimming the resting samples at the start and the end: the samples
//      within `rest_fraction` x the demo's extent of its first (last)
//      position, keeping the last (first) of them;
//   5. resampling by time or by arc length (linear interpolation), optional.
// Every change is counted in a per-demo report; no demo is dropped.

#include <string>
#include <vector>

#include "learn/demos_io/demo_set.h"

namespace kg {

enum class ResampleMode {
  kNone,       // keep the recorded samples
  kTime,       // uniform in time, step `resample_step` s
  kArcLength,  // uniform in arc length, step `resample_step` position units
};

// "none", "time", "arc" (the CLI's names). Parse throws kg::ArgumentError.
const char* ToString(ResampleMode mode);
ResampleMode ParseResampleMode(const std::string& text);

struct DemoCleanOptions {
  bool repair_glitches = true;
  double glitch_factor = 4.0;      // a step is a glitch when longer than factor x the expected step
  double glitch_floor = 0.01;      // ... plus this x the demo's extent (noise at rest)
  int smooth_half_window = 2;      // Savitzky-Golay samples either side; 0: no smoothing
  int derivative_half_window = 4;  // differentiator window when velocities are derived
  bool trim_rest = true;
  double rest_fraction = 0.002;  // resting: within this x the demo's extent of its end point
  ResampleMode resample = ResampleMode::kNone;
  double resample_step = 0;  // s (kTime) or position units (kArcLength), > 0 when resampling

  bool IsValid(std::string* error) const;
};

struct DemoGlitch {
  int line = 0;            // file line of the sample after the jump (1-based), 0 when unknown
  double jump = 0;         // position units, length of the inconsistent step
  double expected = 0;     // position units, the step the velocities/neighbours allow
  bool spike = false;      // true: one sample out and back; false: a lasting jump (gap refilled)
  double gap_seconds = 0;  // lasting jump: time inserted
  int samples_inserted = 0;
};

struct DemoCleanEntry {
  int id = 0;
  int samples_in = 0;
  int samples_out = 0;
  std::vector<DemoGlitch> glitches;
  bool smoothed = false;
  double max_smoothing_change = 0;  // position units, largest move of a sample by smoothing
  bool velocities_derived = false;
  int trimmed_start = 0;  // resting samples removed at the start
  int trimmed_end = 0;
  double duration_in = 0;  // s
  double duration_out = 0;
};

struct DemoCleanReport {
  std::vector<DemoCleanEntry> demos;

  int num_glitches() const;
  // One line per demo, then a total line.
  std::string Text() const;
};

// Cleans every demo of `set` (positions in any frame). Throws kg::InputError
// "<source>:<line>: ..." for a jump too large to be a glitch and
// kg::ArgumentError for invalid options.
DemoSet CleanDemos(const DemoSet& set, const DemoCleanOptions& options, DemoCleanReport* report);

}  // namespace kg
