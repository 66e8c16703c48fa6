#include "bench/corruption/bundle_kill.h"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <optional>
#include <random>
#include <thread>

#include "runtime/bundle/bundle_seal.h"
#include "runtime/common/error.h"
#include "runtime/common/file_bytes.h"
#include "runtime/pipeline/object_model.h"
#include "viz/figure.h"

namespace kg {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

struct Child {
  pid_t pid = -1;
  Clock::time_point start;
};

// Starts `kgrasp bundle build --object O --demos D -o OUT --force`, its output
// to `log`, under a file-size limit of `limit` bytes (0: none).
Child StartBuild(const BundleKillOptions& o, const fs::path& out, const fs::path& log,
                 std::int64_t limit) {
  const std::vector<std::string> args = {o.kgrasp.string(), "bundle",  "build",          "--object",
                                         o.object,          "--demos", o.demos.string(), "-o",
                                         out.string(),      "--force"};
  std::fflush(nullptr);
  Child c;
  c.start = Clock::now();
  c.pid = ::fork();
  if (c.pid < 0) throw InputError("bench kill: cannot fork");
  if (c.pid == 0) {
    if (limit > 0) {
      const rlimit lim{static_cast<rlim_t>(limit), static_cast<rlim_t>(limit)};
      ::setrlimit(RLIMIT_FSIZE, &lim);
    }
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      ::dup2(fd, 1);
      ::dup2(fd, 2);
    }
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return c;
}

// A waitpid status as a shell gives it: the exit code, or 128 + the signal.
int ExitCode(int status) {
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// Waits for the child; returns its ExitCode.
int Wait(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return ExitCode(status);
}

// The "<out>.tmp.<pid>..." files beside `out`: every writer's (pid < 0) or
// those of process `pid`.
int Temporaries(const fs::path& out, pid_t pid = -1) {
  const std::string prefix =
      out.filename().string() + ".tmp." + (pid < 0 ? std::string() : std::to_string(pid) + ".");
  int n = 0;
  for (const auto& e : fs::directory_iterator(out.parent_path())) {
    if (e.path().filename().string().rfind(prefix, 0) == 0) ++n;
  }
  return n;
}

// Sends SIGKILL `at` seconds after the start or, when `out` is given, `at`
// seconds after the child's temporary of `out` appeared (the write has
// begun), unless the child exited first.
// Returns true when it had exited (`*code` set). `*killed_at` is the moment
// of the signal, seconds after the start.
bool KillAt(const Child& c, double at, const fs::path& out, int* code, double* killed_at) {
  std::optional<Clock::time_point> deadline;
  if (out.empty())
    deadline =
        c.start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(at));
  for (;;) {
    int status = 0;
    if (::waitpid(c.pid, &status, WNOHANG) == c.pid) {
      *code = ExitCode(status);
      *killed_at = Seconds(Clock::now() - c.start);
      return true;
    }
    if (!deadline && Temporaries(out, c.pid) > 0) {
      deadline = Clock::now() +
                 std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(at));
    }
    if (deadline && Clock::now() >= *deadline) break;
    std::this_thread::sleep_for(std::chrono::microseconds(deadline ? 20 : 200));
  }
  ::kill(c.pid, SIGKILL);
  *killed_at = Seconds(Clock::now() - c.start);
  *code = Wait(c.pid);
  return false;
}

// What is under the output name now, against the bundle before the trial.
KillOutcome Judge(const fs::path& out, const std::string& before, std::string* detail) {
  if (!fs::exists(out)) {
    *detail = "no file under the output name";
    return KillOutcome::kDamaged;
  }
  if (ReadFileBytes(out) == before) return KillOutcome::kOldIntact;
  try {
    VerifyBundleSeal(out);
    LoadObjectModel(out);
    return KillOutcome::kNewValid;
  } catch (const std::exception& e) {
    *detail = e.what();
    return KillOutcome::kDamaged;
  }
}

const char* ToString(KillKind k) {
  switch (k) {
    case KillKind::kRandomMoment:
      return "sigkill_random";
    case KillKind::kDuringWrite:
      return "sigkill_write";
    case KillKind::kFileSizeLimit:
      return "fsize_limit";
  }
  return "?";
}

const char* Describe(KillKind k) {
  switch (k) {
    case KillKind::kRandomMoment:
      return "SIGKILL, random moment";
    case KillKind::kDuringWrite:
      return "SIGKILL, during write";
    case KillKind::kFileSizeLimit:
      return "file-size limit";
  }
  return "?";
}

constexpr KillKind kKinds[] = {KillKind::kRandomMoment, KillKind::kDuringWrite,
                               KillKind::kFileSizeLimit};

const char* ToString(KillOutcome o) {
  switch (o) {
    case KillOutcome::kOldIntact:
      return "old_intact";
    case KillOutcome::kNewValid:
      return "new_valid";
    case KillOutcome::kDamaged:
      return "damaged";
  }
  return "?";
}

}  // namespace

bool BundleKillOptions::IsValid(std::string* error) const {
  auto fail = [&](const char* why) {
    if (error) *error = why;
    return false;
  };
  if (kgrasp.empty()) return fail("the kgrasp executable is not given");
  if (object.empty()) return fail("the object is not given");
  if (work.empty()) return fail("the work folder is not given");
  if (kills < 0 || write_kills < 0 || limits < 0 || kills + write_kills + limits == 0)
    return fail("need kills, write kills and limits >= 0, one of them >= 1");
  return true;
}

int BundleKillResult::Count(KillOutcome outcome) const {
  int n = 0;
  for (const KillTrial& t : trials) n += t.outcome == outcome ? 1 : 0;
  return n;
}

bool BundleKillResult::Clean() const {
  return Count(KillOutcome::kDamaged) == 0 && temporaries_after_final_write == 0;
}

BundleKillResult RunBundleKill(const BundleKillOptions& options, const KillProgress& progress) {
  std::string why;
  if (!options.IsValid(&why)) throw ArgumentError("bench kill: " + why);
  std::error_code ec;
  fs::create_directories(options.work, ec);
  if (!fs::is_directory(options.work) || !fs::is_empty(options.work)) {
    throw InputError(options.work.string() + ": the work folder must be a new or empty folder");
  }
  const auto t0 = Clock::now();
  BundleKillResult result;
  result.options = options;
  const fs::path out = options.work / (options.object + ".h5");
  const fs::path log = options.work / "build.log";

  const Child ref = StartBuild(options, out, log, 0);
  const int ref_code = Wait(ref.pid);
  result.build_s = Seconds(Clock::now() - ref.start);
  if (ref_code != 0 || !fs::exists(out)) {
    throw InputError(log.string() + ": the uninterrupted build failed (exit " +
                     std::to_string(ref_code) + "); nothing to kill");
  }
  result.bundle_bytes = static_cast<std::int64_t>(fs::file_size(out));

  std::mt19937 rng(options.seed);
  // The kill moments are drawn over the shortest build seen so far: the
  // machine's speed varies, and a moment past the end kills nothing.
  double shortest_build_s = result.build_s;
  std::uniform_real_distribution<double> write_delay(0.0, 0.002);
  std::uniform_int_distribution<std::int64_t> limit(1, result.bundle_bytes - 1);
  std::vector<KillKind> kinds(static_cast<size_t>(options.kills), KillKind::kRandomMoment);
  kinds.insert(kinds.end(), static_cast<size_t>(options.write_kills), KillKind::kDuringWrite);
  kinds.insert(kinds.end(), static_cast<size_t>(options.limits), KillKind::kFileSizeLimit);
  for (size_t i = 0; i < kinds.size(); ++i) {
    KillTrial t;
    t.kind = kinds[i];
    const std::string before = ReadFileBytes(out);
    if (t.kind == KillKind::kFileSizeLimit) {
      t.limit_bytes = limit(rng);
      const Child c = StartBuild(options, out, log, t.limit_bytes);
      t.exit_code = Wait(c.pid);
      t.finished = true;
    } else {
      const bool at_write = t.kind == KillKind::kDuringWrite;
      const Child c = StartBuild(options, out, log, 0);
      const double at = at_write ? write_delay(rng)
                                 : std::uniform_real_distribution<double>(0, shortest_build_s)(rng);
      t.finished = KillAt(c, at, at_write ? out : fs::path(), &t.exit_code, &t.kill_at_s);
      if (t.finished && t.exit_code == 0)
        shortest_build_s = std::min(shortest_build_s, t.kill_at_s);
    }
    t.outcome = Judge(out, before, &t.detail);
    if (t.kind == KillKind::kFileSizeLimit && t.exit_code != 1 &&
        t.outcome != KillOutcome::kDamaged) {
      t.outcome = KillOutcome::kDamaged;
      t.detail = "the limited build exited " + std::to_string(t.exit_code) + ", expected 1";
    }
    t.temporaries = Temporaries(out);
    result.trials.push_back(t);
    if (progress) progress(static_cast<int>(i) + 1, static_cast<int>(kinds.size()));
  }
  const Child last = StartBuild(options, out, log, 0);
  if (Wait(last.pid) != 0) throw InputError(log.string() + ": the final build failed");
  result.temporaries_after_final_write = Temporaries(out);
  result.wall_s = Seconds(Clock::now() - t0);
  return result;
}

namespace {

struct KindCounts {
  int trials = 0, old_intact = 0, new_valid = 0, damaged = 0, finished_first = 0,
      left_temporaries = 0;
};

KindCounts CountKind(const BundleKillResult& r, KillKind kind) {
  KindCounts c;
  for (const KillTrial& t : r.trials) {
    if (t.kind != kind) continue;
    ++c.trials;
    c.old_intact += t.outcome == KillOutcome::kOldIntact ? 1 : 0;
    c.new_valid += t.outcome == KillOutcome::kNewValid ? 1 : 0;
    c.damaged += t.outcome == KillOutcome::kDamaged ? 1 : 0;
    c.finished_first += kind != KillKind::kFileSizeLimit && t.finished ? 1 : 0;
    c.left_temporaries += t.temporaries > 0 ? 1 : 0;
  }
  return c;
}

}  // namespace

std::vector<std::string> BundleKillReport(const BundleKillResult& r) {
  std::vector<std::string> lines;
  char buf[256];
  std::snprintf(buf, sizeof(buf), "bundle %s: %lld bytes, an uninterrupted build takes %.1f s",
                r.options.object.c_str(), static_cast<long long>(r.bundle_bytes), r.build_s);
  lines.emplace_back(buf);
  for (KillKind kind : kKinds) {
    const KindCounts c = CountKind(r, kind);
    if (c.trials == 0) continue;
    std::snprintf(buf, sizeof(buf),
                  "%-23s %3d trials: %3d old bundle intact, %3d new bundle complete, %d damaged; "
                  "%d finished first, %d left temporaries",
                  Describe(kind), c.trials, c.old_intact, c.new_valid, c.damaged, c.finished_first,
                  c.left_temporaries);
    lines.emplace_back(buf);
  }
  for (const KillTrial& t : r.trials) {
    if (t.outcome == KillOutcome::kDamaged) lines.push_back("  damaged: " + t.detail);
  }
  std::snprintf(buf, sizeof(buf), "temporaries after the final complete write: %d (%.0f s)",
                r.temporaries_after_final_write, r.wall_s);
  lines.emplace_back(buf);
  return lines;
}

nlohmann::json BundleKillJson(const BundleKillResult& r) {
  nlohmann::json trials = nlohmann::json::array();
  for (const KillTrial& t : r.trials) {
    nlohmann::json j = {{"kind", ToString(t.kind)},
                        {"finished", t.finished},
                        {"exit_code", t.exit_code},
                        {"outcome", ToString(t.outcome)},
                        {"temporaries", t.temporaries}};
    if (t.kind == KillKind::kFileSizeLimit) {
      j["limit_bytes"] = t.limit_bytes;
    } else {
      j["kill_at_s"] = t.kill_at_s;
    }
    if (!t.detail.empty()) j["detail"] = t.detail;
    trials.push_back(j);
  }
  nlohmann::json by_kind = nlohmann::json::array();
  for (KillKind kind : kKinds) {
    const KindCounts c = CountKind(r, kind);
    if (c.trials == 0) continue;
    by_kind.push_back({{"kind", ToString(kind)},
                       {"trials", c.trials},
                       {"old_intact", c.old_intact},
                       {"new_valid", c.new_valid},
                       {"damaged", c.damaged},
                       {"finished_first", c.finished_first},
                       {"left_temporaries", c.left_temporaries}});
  }
  return {{"summary",
           {{"object", r.options.object},
            {"bundle_bytes", r.bundle_bytes},
            {"build_s", r.build_s},
            {"trials", r.trials.size()},
            {"old_intact", r.Count(KillOutcome::kOldIntact)},
            {"new_valid", r.Count(KillOutcome::kNewValid)},
            {"damaged", r.Count(KillOutcome::kDamaged)},
            {"temporaries_after_final_write", r.temporaries_after_final_write},
            {"clean", r.Clean()},
            {"wall_s", r.wall_s}}},
          {"by_kind", by_kind},
          {"trials", trials}};
}

std::string BundleKillFigurePng(const BundleKillResult& r) {
  viz::Figure fig(1500, 420, 1, 3);
  fig.SetTitle("kgrasp bundle build interrupted: " + r.options.object + " (" +
               std::to_string(r.Count(KillOutcome::kDamaged)) + " damaged of " +
               std::to_string(r.trials.size()) + ")");
  const KillOutcome outcomes[] = {KillOutcome::kOldIntact, KillOutcome::kNewValid,
                                  KillOutcome::kDamaged};
  for (int p = 0; p < 3; ++p) {
    const KillKind kind = kKinds[p];
    viz::Panel& panel = fig.panel(0, p);
    panel.SetTitle(Describe(kind));
    panel.SetLabels(kind == KillKind::kFileSizeLimit
                        ? "limit (fraction of the bundle's size)"
                        : "kill moment (fraction of an uninterrupted build)",
                    "trial");
    for (int k = 0; k < 3; ++k) {
      std::vector<double> x, y;
      for (size_t i = 0; i < r.trials.size(); ++i) {
        const KillTrial& t = r.trials[i];
        if (t.kind != kind || t.outcome != outcomes[k]) continue;
        x.push_back(kind == KillKind::kFileSizeLimit
                        ? static_cast<double>(t.limit_bytes) / static_cast<double>(r.bundle_bytes)
                        : t.kill_at_s / r.build_s);
        y.push_back(static_cast<double>(i));
      }
      if (!x.empty()) panel.Scatter(x, y, viz::Palette(k == 2 ? 3 : k), 4.0, ToString(outcomes[k]));
    }
  }
  return fig.EncodePng();
}

}  // namespace kg
