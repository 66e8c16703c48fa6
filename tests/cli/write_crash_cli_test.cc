// `kgrasp bundle build` killed mid-write, or stopped by the file-size limit:
// the bundle already under the output name is intact, and no partial file is
// left once the next write has run.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "runtime/common/file_bytes.h"
#include "tests/testing/test_paths.h"

namespace kg {
namespace {

namespace fs = std::filesystem;

// Starts kgrasp with `args`, its output to `log`, under a file-size limit of
// `fsize_limit` bytes (0: none).
pid_t Start(const std::vector<std::string>& args, const fs::path& log, rlim_t fsize_limit) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (fsize_limit > 0) {
      const rlimit lim{fsize_limit, fsize_limit};
      ::setrlimit(RLIMIT_FSIZE, &lim);
    }
    std::FILE* out = std::freopen(log.c_str(), "w", stdout);
    if (out != nullptr) ::dup2(::fileno(stdout), 2);
    std::vector<char*> argv{const_cast<char*>(KG_CLI)};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(KG_CLI, argv.data());
    ::_exit(127);
  }
  return pid;
}

int Wait(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::vector<fs::path> Temporaries(const fs::path& dir) {
  std::vector<fs::path> t;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().filename().string().find(".tmp.") != std::string::npos) t.push_back(e.path());
  }
  return t;
}

TEST(WriteCrashCli, ABundleSurvivesAKilledOrLimitedRebuild) {
  ASSERT_TRUE(fs::exists(KG_CLI)) << "build the kgrasp target first: " << KG_CLI;
  const fs::path dir = testing::FreshTempDir("write_crash");
  const fs::path bundle = dir / "can.h5", log = dir / "log.txt";
  const std::vector<std::string> build = {
      "bundle",   "build",   "--object",
      "soda_can", "--demos", (testing::SourceDir() / "demos").string(),
      "--force",  "-o",      bundle.string()};
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(Wait(Start(build, log, 0)), 0) << ReadFileBytes(log);
  const auto build_time = std::chrono::steady_clock::now() - t0;
  const std::string good = ReadFileBytes(bundle);
  ASSERT_GT(good.size(), 100000u);

  // The file-size limit: the write fails with EFBIG, reported, cleaned up.
  const auto t1 = std::chrono::steady_clock::now();
  EXPECT_EQ(Wait(Start(build, log, 64 * 1024)), 1) << ReadFileBytes(log);
  // It ran up to the write: the shorter of the two runs bounds a build's time
  // on a machine whose load changes.
  const auto shortest = std::min(build_time, std::chrono::steady_clock::now() - t1);
  EXPECT_NE(ReadFileBytes(log).find(bundle.string()), std::string::npos) << ReadFileBytes(log);
  EXPECT_TRUE(ReadFileBytes(bundle) == good);
  EXPECT_TRUE(Temporaries(dir).empty());

  // SIGKILL while it builds and writes: the old bundle stays; the temporary
  // the killed process left is removed by the next write.
  const pid_t pid = Start(build, log, 0);
  std::this_thread::sleep_for(shortest / 2);
  ::kill(pid, SIGKILL);
  EXPECT_EQ(Wait(pid), 128 + SIGKILL) << "finished before the kill";
  EXPECT_TRUE(ReadFileBytes(bundle) == good);
  ASSERT_EQ(Wait(Start(build, log, 0)), 0) << ReadFileBytes(log);
  EXPECT_TRUE(Temporaries(dir).empty());
}

}  // namespace
}  // namespace kg
