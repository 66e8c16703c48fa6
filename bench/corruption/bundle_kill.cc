#include "bench/corruption/bundle_kill.h"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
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

// Waits for the child; returns its exit code, or 128 + signal.
int Wait(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// Sends SIGKILL at `at` seconds after the start unless the child exited
// first. Returns true when it had exited (`*code` set).
bool KillAt(const Child& c, double at, int* code) {
  const Clock::time_point deadline =
      c.start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(at));
  for (;;) {
    int status = 0;
    const pid_t r = ::waitpid(c.pid, &status, WNOHANG);
    if (r == c.pid) {
      *code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      return true;
    }
    if (Clock::now() >= deadline) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ::kill(c.pid, SIGKILL);
  *code = Wait(c.pid);
  return false;
}

int Temporaries(const fs::path& out) {
  const std::string prefix = out.filename().string() + ".tmp.";
  int n = 0;
  for (const auto& e : fs::directory_iterator(out.parent_path())) {
    if (e.path().filename().string().rfind(prefix, 0) == 0) ++n;
  }
  return n;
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
  if (kills < 0 || limits < 0 || kills + limits == 0) return fail("need kills + limits >= 1");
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
  std::uniform_real_distribution<double> moment(0.0, 1.05 * result.build_s);
  std::uniform_int_distribution<std::int64_t> limit(1, result.bundle_bytes - 1);
  const int total = options.kills + options.limits;
  for (int i = 0; i < total; ++i) {
    KillTrial t;
    t.fsize_limit = i >= options.kills;
    const std::string before = ReadFileBytes(out);
    if (t.fsize_limit) {
      t.limit_bytes = limit(rng);
      const Child c = StartBuild(options, out, log, t.limit_bytes);
      t.exit_code = Wait(c.pid);
      t.finished = true;
    } else {
      t.kill_at_s = moment(rng);
      const Child c = StartBuild(options, out, log, 0);
      t.finished = KillAt(c, t.kill_at_s, &t.exit_code);
    }
    t.outcome = Judge(out, before, &t.detail);
    if (t.fsize_limit && t.exit_code != 1 && t.outcome != KillOutcome::kDamaged) {
      t.outcome = KillOutcome::kDamaged;
      t.detail = "the limited build exited " + std::to_string(t.exit_code) + ", expected 1";
    }
    t.temporaries = Temporaries(out);
    result.trials.push_back(t);
    if (progress) progress(i + 1, total);
  }
  const Child last = StartBuild(options, out, log, 0);
  if (Wait(last.pid) != 0) throw InputError(log.string() + ": the final build failed");
  result.temporaries_after_final_write = Temporaries(out);
  result.wall_s = Seconds(Clock::now() - t0);
  return result;
}

std::vector<std::string> BundleKillReport(const BundleKillResult& r) {
  auto count = [&](bool limit, auto pred) {
    int n = 0;
    for (const KillTrial& t : r.trials) n += t.fsize_limit == limit && pred(t) ? 1 : 0;
    return n;
  };
  std::vector<std::string> lines;
  char buf[256];
  std::snprintf(buf, sizeof(buf), "bundle %s: %lld bytes, an uninterrupted build takes %.1f s",
                r.options.object.c_str(), static_cast<long long>(r.bundle_bytes), r.build_s);
  lines.emplace_back(buf);
  for (bool limit : {false, true}) {
    const int n = count(limit, [](const KillTrial&) { return true; });
    if (n == 0) continue;
    std::snprintf(
        buf, sizeof(buf),
        "%-16s %3d trials: %3d old bundle intact, %3d new bundle complete, %d damaged; "
        "%d finished first, %d left temporaries",
        limit ? "file-size limit" : "SIGKILL", n,
        count(limit, [](const KillTrial& t) { return t.outcome == KillOutcome::kOldIntact; }),
        count(limit, [](const KillTrial& t) { return t.outcome == KillOutcome::kNewValid; }),
        count(limit, [](const KillTrial& t) { return t.outcome == KillOutcome::kDamaged; }),
        count(limit, [](const KillTrial& t) { return !t.fsize_limit && t.finished; }),
        count(limit, [](const KillTrial& t) { return t.temporaries > 0; }));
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
    nlohmann::json j = {{"kind", t.fsize_limit ? "fsize_limit" : "sigkill"},
                        {"finished", t.finished},
                        {"exit_code", t.exit_code},
                        {"outcome", ToString(t.outcome)},
                        {"temporaries", t.temporaries}};
    if (t.fsize_limit) {
      j["limit_bytes"] = t.limit_bytes;
    } else {
      j["kill_at_s"] = t.kill_at_s;
    }
    if (!t.detail.empty()) j["detail"] = t.detail;
    trials.push_back(j);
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
          {"trials", trials}};
}

std::string BundleKillFigurePng(const BundleKillResult& r) {
  viz::Figure fig(1100, 420, 1, 2);
  fig.SetTitle("kgrasp bundle build interrupted: " + r.options.object + " (" +
               std::to_string(r.Count(KillOutcome::kDamaged)) + " damaged of " +
               std::to_string(r.trials.size()) + ")");
  const KillOutcome outcomes[] = {KillOutcome::kOldIntact, KillOutcome::kNewValid,
                                  KillOutcome::kDamaged};
  for (int p = 0; p < 2; ++p) {
    viz::Panel& panel = fig.panel(0, p);
    const bool limit = p == 1;
    panel.SetTitle(limit ? "file-size limit (ulimit -f)" : "SIGKILL at a random moment");
    panel.SetLabels(limit ? "limit (fraction of the bundle's size)"
                          : "kill moment (fraction of an uninterrupted build)",
                    "trial");
    for (int k = 0; k < 3; ++k) {
      std::vector<double> x, y;
      for (size_t i = 0; i < r.trials.size(); ++i) {
        const KillTrial& t = r.trials[i];
        if (t.fsize_limit != limit || t.outcome != outcomes[k]) continue;
        x.push_back(limit ? static_cast<double>(t.limit_bytes) / r.bundle_bytes
                          : t.kill_at_s / r.build_s);
        y.push_back(static_cast<double>(i));
      }
      if (!x.empty()) panel.Scatter(x, y, viz::Palette(k == 2 ? 3 : k), 4.0, ToString(outcomes[k]));
    }
  }
  return fig.EncodePng();
}

}  // namespace kg
