#include "bench/corruption/bundle_corruption.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <random>

#include "runtime/common/error.h"
#include "runtime/common/file_bytes.h"
#include "runtime/pipeline/object_model.h"

namespace kg {
namespace {

namespace fs = std::filesystem;

enum class Outcome { kRefused, kAccepted, kErrored, kCrashed, kHung };

struct Trial {
  Outcome outcome = Outcome::kRefused;
  std::string reason;  // the refusal's message without the file name
};

void WriteNew(const fs::path& p, const char* data, std::size_t n) {
  const int fd = ::open(p.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError(p.string() + ": cannot create: " + std::strerror(errno));
  const bool ok = n == 0 || ::write(fd, data, n) == static_cast<ssize_t>(n);
  ::close(fd);
  if (!ok) throw InputError(p.string() + ": cannot write");
}

void WriteByteAt(const fs::path& p, std::int64_t offset, char value) {
  const int fd = ::open(p.c_str(), O_WRONLY | O_CLOEXEC);
  const bool ok = fd >= 0 && ::pwrite(fd, &value, 1, offset) == 1;
  if (fd >= 0) ::close(fd);
  if (!ok) throw InputError(p.string() + ": cannot write byte " + std::to_string(offset));
}

// "<file>: corrupt: the checksum ..." -> "corrupt"
std::string ReasonKey(const std::string& message, const fs::path& file) {
  std::string m = message;
  const std::string prefix = file.string() + ": ";
  if (m.rfind(prefix, 0) == 0) m = m.substr(prefix.size());
  const auto colon = m.find(':');
  return m.substr(0, std::min<std::size_t>(colon, 60));
}

// Loads `file` with LoadObjectModel in a child process.
Trial LoadInChild(const fs::path& file, int timeout_s) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) throw InputError("cannot create a pipe");
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw InputError("cannot fork");
  if (pid == 0) {
    ::close(fds[0]);
    ::alarm(static_cast<unsigned>(timeout_s));
    int code = 0;
    std::string message;
    try {
      LoadObjectModel(file);
    } catch (const InputError& e) {
      code = 1;
      message = e.what();
    } catch (...) {
      code = 3;
    }
    if (!message.empty()) {
      const ssize_t w = ::write(fds[1], message.data(), message.size());
      (void)w;
    }
    ::_exit(code);
  }
  ::close(fds[1]);
  std::string message;
  char buf[4096];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof(buf))) != 0;) {
    if (n < 0) {
      if (errno == EINTR) continue;
      break;
    }
    message.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  Trial t;
  if (WIFSIGNALED(status)) {
    t.outcome = WTERMSIG(status) == SIGALRM ? Outcome::kHung : Outcome::kCrashed;
  } else if (WEXITSTATUS(status) == 0) {
    t.outcome = Outcome::kAccepted;
  } else if (WEXITSTATUS(status) == 1) {
    t.outcome = Outcome::kRefused;
    t.reason = ReasonKey(message, file);
  } else {
    t.outcome = Outcome::kErrored;
  }
  return t;
}

void Count(CorruptionCounts& c, const Trial& t) {
  ++c.tried;
  switch (t.outcome) {
    case Outcome::kRefused:
      ++c.refused;
      ++c.reasons[t.reason];
      break;
    case Outcome::kAccepted:
      ++c.accepted;
      break;
    case Outcome::kErrored:
      ++c.errored;
      break;
    case Outcome::kCrashed:
      ++c.crashed;
      break;
    case Outcome::kHung:
      ++c.hung;
      break;
  }
}

nlohmann::json CountsJson(const CorruptionCounts& c) {
  return {{"tried", c.tried},     {"refused", c.refused}, {"accepted", c.accepted},
          {"errored", c.errored}, {"crashed", c.crashed}, {"hung", c.hung},
          {"reasons", c.reasons}};
}

std::string CountsLine(const std::string& what, const CorruptionCounts& c) {
  char line[256];
  std::snprintf(line, sizeof(line),
                "%-34s tried %5d  refused %5d  accepted %d  errored %d  crashed %d  hung %d",
                what.c_str(), c.tried, c.refused, c.accepted, c.errored, c.crashed, c.hung);
  return line;
}

}  // namespace

bool BundleCorruptionOptions::IsValid(std::string* error) const {
  std::string why;
  if (bundles.empty()) why = "no bundles given";
  if (flips < 0 || truncations < 0) why = "flips and truncations must be >= 0";
  if (timeout_s < 1) why = "timeout_s must be >= 1";
  if (error) *error = why;
  return why.empty();
}

void CorruptionCounts::Add(const CorruptionCounts& o) {
  tried += o.tried;
  refused += o.refused;
  accepted += o.accepted;
  errored += o.errored;
  crashed += o.crashed;
  hung += o.hung;
  for (const auto& [k, v] : o.reasons) reasons[k] += v;
}

CorruptionCounts BundleCorruptionResult::Total() const {
  CorruptionCounts t;
  for (const auto& r : rows) {
    t.Add(r.flips);
    t.Add(r.truncations);
  }
  return t;
}

bool BundleCorruptionResult::Clean() const {
  const CorruptionCounts t = Total();
  return t.refused == t.tried;
}

BundleCorruptionResult RunBundleCorruption(const BundleCorruptionOptions& options,
                                           const CorruptionProgress& progress) {
  std::string why;
  if (!options.IsValid(&why)) throw ArgumentError("bundle corruption: " + why);
  const auto start = std::chrono::steady_clock::now();
  BundleCorruptionResult result;
  result.options = options;
  std::mt19937_64 rng(options.seed);
  const fs::path dir = fs::temp_directory_path() / ("kg_corrupt_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  struct Cleanup {
    fs::path dir;
    ~Cleanup() {
      std::error_code ec;
      fs::remove_all(dir, ec);
    }
  } cleanup{dir};
  const int total =
      static_cast<int>(options.bundles.size()) * (options.flips + options.truncations);
  int done = 0;
  for (const fs::path& bundle : options.bundles) {
    const Trial as_is = LoadInChild(bundle, options.timeout_s);
    if (as_is.outcome != Outcome::kAccepted) {
      throw InputError(bundle.string() + ": does not load as it is (" +
                       (as_is.reason.empty() ? "no reason" : as_is.reason) +
                       "): nothing to corrupt");
    }
    const std::string bytes = ReadFileBytes(bundle, "the bundle");
    BundleCorruptionRow row;
    row.bundle = bundle;
    row.bytes = static_cast<std::int64_t>(bytes.size());
    const fs::path copy = dir / bundle.filename();
    WriteNew(copy, bytes.data(), bytes.size());
    std::uniform_int_distribution<std::int64_t> offset(0, row.bytes - 1);
    std::uniform_int_distribution<int> value(1, 255);
    for (int i = 0; i < options.flips; ++i) {
      const std::int64_t at = offset(rng);
      const auto original = bytes[static_cast<std::size_t>(at)];
      WriteByteAt(copy, at, static_cast<char>(original ^ static_cast<char>(value(rng))));
      Count(row.flips, LoadInChild(copy, options.timeout_s));
      WriteByteAt(copy, at, original);
      if (progress) progress(++done, total);
    }
    for (int i = 0; i < options.truncations; ++i) {
      const fs::path cut = dir / ("cut_" + std::to_string(i) + ".h5");
      WriteNew(cut, bytes.data(), static_cast<std::size_t>(offset(rng)));
      Count(row.truncations, LoadInChild(cut, options.timeout_s));
      fs::remove(cut);
      if (progress) progress(++done, total);
    }
    result.rows.push_back(std::move(row));
  }
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

std::vector<std::string> BundleCorruptionReport(const BundleCorruptionResult& result) {
  std::vector<std::string> lines;
  for (const auto& r : result.rows) {
    const std::string name = r.bundle.filename().string();
    lines.push_back(CountsLine(name + " (byte changed)", r.flips));
    lines.push_back(CountsLine(name + " (cut short)", r.truncations));
  }
  const CorruptionCounts t = result.Total();
  lines.push_back(CountsLine("all", t));
  for (const auto& [reason, n] : t.reasons) {
    lines.push_back("  refused as \"" + reason + "\": " + std::to_string(n));
  }
  char tail[128];
  std::snprintf(tail, sizeof(tail), "%s in %.1f s",
                result.Clean() ? "every corrupted copy refused" : "NOT every copy refused",
                result.wall_s);
  lines.emplace_back(tail);
  return lines;
}

nlohmann::json BundleCorruptionJson(const BundleCorruptionResult& result) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& r : result.rows) {
    rows.push_back({{"bundle", r.bundle.string()},
                    {"bytes", r.bytes},
                    {"flips", CountsJson(r.flips)},
                    {"truncations", CountsJson(r.truncations)}});
  }
  nlohmann::json summary = CountsJson(result.Total());
  summary["wall_s"] = result.wall_s;
  summary["seed"] = result.options.seed;
  summary["clean"] = result.Clean();
  return {{"summary", summary}, {"bundles", rows}};
}

}  // namespace kg
