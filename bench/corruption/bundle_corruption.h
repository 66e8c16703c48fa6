#pragma once
// `kgrasp bench bundles`: corrupted copies of model bundles, each loaded by
// the runtime (LoadObjectModel) in a child process of its own, so that a
// crash or a hang is counted instead of ending the campaign. Two kinds of
// damage per bundle: one byte changed at a random offset (xor with a random
// non-zero value), and the file cut at a random length. Every copy differs
// from the bundle that was written, so the only right answer is a refusal
// (kg::InputError); "accepted" counts copies the runtime took as valid.
//
//   BundleCorruptionOptions o;
//   o.bundles = {"out/bundles/mug.h5"};
//   BundleCorruptionResult r = RunBundleCorruption(o);
//   r.Total().accepted  // 0 when every corrupted copy was refused

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace kg {

struct BundleCorruptionOptions {
  std::vector<std::filesystem::path> bundles;  // sealed bundles that load as they are
  int flips = 1000;                            // one-byte changes per bundle (>= 0)
  int truncations = 100;                       // cuts per bundle (>= 0)
  std::uint32_t seed = 1;                      // of the offsets, values and lengths
  int timeout_s = 20;                          // a child loading longer than this is a hang

  bool IsValid(std::string* error) const;
};

// What happened to the corrupted copies of one kind of damage.
struct CorruptionCounts {
  int tried = 0;
  int refused = 0;                     // kg::InputError: the clean answer
  int accepted = 0;                    // loaded as valid although the bytes differ
  int errored = 0;                     // another exception type escaped
  int crashed = 0;                     // the child died of a signal
  int hung = 0;                        // the child ran past the timeout
  std::map<std::string, int> reasons;  // refusals by the first words of the message

  void Add(const CorruptionCounts& o);
};

struct BundleCorruptionRow {
  std::filesystem::path bundle;
  std::int64_t bytes = 0;
  CorruptionCounts flips, truncations;
};

struct BundleCorruptionResult {
  BundleCorruptionOptions options;
  std::vector<BundleCorruptionRow> rows;
  double wall_s = 0;

  CorruptionCounts Total() const;
  bool Clean() const;  // every copy refused: nothing accepted, errored, crashed or hung
};

// Called after each corrupted copy with the count done so far.
using CorruptionProgress = std::function<void(int done, int total)>;

// Throws kg::ArgumentError for invalid options, kg::InputError naming the
// bundle when one does not load as it is (nothing to corrupt) or the copies
// cannot be written.
BundleCorruptionResult RunBundleCorruption(const BundleCorruptionOptions& options,
                                           const CorruptionProgress& progress = nullptr);

// A line per bundle and kind, then the totals.
std::vector<std::string> BundleCorruptionReport(const BundleCorruptionResult& result);

// {"summary": {tried, refused, accepted, errored, crashed, hung, wall_s},
//  "bundles": [{bundle, bytes, flips: {...}, truncations: {...}}]}
nlohmann::json BundleCorruptionJson(const BundleCorruptionResult& result);

}  // namespace kg
