#pragma once
// `kgrasp bench kill`: `kgrasp bundle build --force` over an existing bundle,
// stopped by SIGKILL at random moments and while it writes (once its
// temporary file has appeared), and run under random file-size limits
// (RLIMIT_FSIZE, `ulimit -f`). After every trial the file under the output
// name must be the previous bundle, byte for byte, or a complete new one that
// loads: never a partial file. Temporaries a killed writer leaves beside it
// are counted, and must be gone after the next complete write.
//
//   BundleKillOptions o;
//   o.kgrasp = "build/kgrasp";
//   o.object = "mug";
//   o.demos = "demos";
//   BundleKillResult r = RunBundleKill(o);
//   r.Clean()  // no trial left a damaged or missing bundle

#include <cstdint>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace kg {

struct BundleKillOptions {
  std::filesystem::path kgrasp;           // the kgrasp executable that builds
  std::string object = "mug";             // a shipped object (`bundle build --object`)
  std::filesystem::path demos = "demos";  // --demos of the build
  std::filesystem::path work;             // folder for the bundle (created; must be empty)
  int kills = 50;                         // SIGKILL at a random moment (>= 0)
  int write_kills = 20;                   // SIGKILL while the bundle is written (>= 0)
  int limits = 10;                        // file-size limit trials (>= 0)
  std::uint32_t seed = 1;                 // of the kill moments and limits

  bool IsValid(std::string* error) const;
};

enum class KillKind {
  kRandomMoment,   // SIGKILL uniform in [0, 1.05] x the uninterrupted build time
  kDuringWrite,    // SIGKILL 0-2 ms after the temporary file appeared
  kFileSizeLimit,  // RLIMIT_FSIZE uniform in [1, bundle size - 1] bytes
};

enum class KillOutcome {
  kOldIntact,  // the previous bundle, byte for byte
  kNewValid,   // a complete new bundle: the build finished before the signal
  kDamaged,    // anything else: missing, partial, or not loading
};

struct KillTrial {
  KillKind kind = KillKind::kRandomMoment;
  double kill_at_s = 0;          // SIGKILL: seconds after the start (exit, when it finished)
  std::int64_t limit_bytes = 0;  // limit trial: RLIMIT_FSIZE
  bool finished = false;         // the build exited before the kill
  int exit_code = 0;             // of a build that exited (limit trials: 1 expected)
  KillOutcome outcome = KillOutcome::kOldIntact;
  int temporaries = 0;  // "<output>.tmp.*" files beside it afterwards
  std::string detail;   // what was wrong, for kDamaged
};

struct BundleKillResult {
  BundleKillOptions options;
  double build_s = 0;  // one uninterrupted build, the scale of the kill moments
  std::int64_t bundle_bytes = 0;
  std::vector<KillTrial> trials;
  int temporaries_after_final_write = 0;  // left once a last build ran to the end
  double wall_s = 0;

  int Count(KillOutcome outcome) const;
  bool Clean() const;  // no trial damaged, no temporary left after the final write
};

using KillProgress = std::function<void(int done, int total)>;

// Throws kg::ArgumentError for invalid options, kg::InputError when the work
// folder cannot be used or the uninterrupted reference build fails.
BundleKillResult RunBundleKill(const BundleKillOptions& options,
                               const KillProgress& progress = nullptr);

std::vector<std::string> BundleKillReport(const BundleKillResult& result);

// {"summary": {...}, "by_kind": [{kind, trials, old_intact, new_valid, damaged,
//  finished_first, left_temporaries}], "trials": [{kind, kill_at_s|limit_bytes,
//  finished, exit_code, outcome, temporaries}]}
nlohmann::json BundleKillJson(const BundleKillResult& result);

// Kill moment (or limit) against outcome, one dot per trial, as a PNG's bytes.
std::string BundleKillFigurePng(const BundleKillResult& result);

}  // namespace kg
