// Untrusted input that claims or holds far more than it is worth: a PCD
// header of 10^12 points, a PLY header of 10^9 faces, a CSV whose second line
// is 1 GB long (a sparse file: no disk). Each command exits 1 with a message
// naming the file, within a bounded peak memory (the child's ru_maxrss).

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/testing/test_paths.h"

namespace kg {
namespace {

namespace fs = std::filesystem;

struct Outcome {
  int exit_code = -1;
  long max_rss_kb = 0;
  std::string err;
};

Outcome RunKgrasp(const std::vector<std::string>& args, const fs::path& dir) {
  const fs::path err = dir / "stderr.txt";
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (std::freopen(err.c_str(), "w", stderr) == nullptr) ::_exit(126);
    if (std::freopen("/dev/null", "w", stdout) == nullptr) ::_exit(126);
    std::vector<char*> argv{const_cast<char*>(KG_CLI)};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(KG_CLI, argv.data());
    ::_exit(127);
  }
  int status = 0;
  rusage usage{};
  ::wait4(pid, &status, 0, &usage);
  std::ifstream in(err);
  Outcome o;
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  o.max_rss_kb = usage.ru_maxrss;
  o.err.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return o;
}

// Peak memory allowed: the executable and its libraries plus the bounded
// reads, far below what the declared sizes would take (4 GB and more).
constexpr long kMaxRssKb = 400 * 1024;

class ResourceLimitsCli : public ::testing::Test {
 protected:
  fs::path dir_ = testing::FreshTempDir("limits");
};

TEST_F(ResourceLimitsCli, APcdHeaderOfATrillionPoints) {
  const fs::path pcd = dir_ / "huge.pcd";
  std::ofstream(pcd) << "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                        "WIDTH 1000000000000\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\n"
                        "POINTS 1000000000000\nDATA binary\n"
                     << std::string(120, '\0');
  const Outcome o = RunKgrasp(
      {"bundle", "build", "--cloud", pcd.string(), "--ppf-only", "-o", (dir_ / "b.h5").string()},
      dir_);
  EXPECT_EQ(o.exit_code, 1) << o.err;
  EXPECT_NE(o.err.find(pcd.string()), std::string::npos) << o.err;
  EXPECT_LT(o.max_rss_kb, kMaxRssKb);
}

TEST_F(ResourceLimitsCli, APlyHeaderOfABillionFaces) {
  const fs::path ply = dir_ / "huge.ply";
  std::ofstream(ply) << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                        "property float y\nproperty float z\nelement face 1000000000\n"
                        "property list uchar int vertex_indices\nend_header\n"
                        "0 0 0\n0.1 0 0\n0 0.1 0\n3 0 1 2\n";
  const Outcome o = RunKgrasp({"mesh", "info", ply.string()}, dir_);
  EXPECT_EQ(o.exit_code, 1) << o.err;
  EXPECT_NE(o.err.find(ply.string() + ": the PLY header declares 1000000000 face"),
            std::string::npos)
      << o.err;
  EXPECT_LT(o.max_rss_kb, kMaxRssKb);
}

TEST_F(ResourceLimitsCli, ACsvLineOfAGigabyte) {
  const fs::path csv = dir_ / "big.csv";
  std::ofstream(csv) << "demo,t,x,y,z\n";
  fs::resize_file(csv, std::uintmax_t{1} << 30);  // sparse: a 1 GiB line of NUL bytes
  const Outcome o =
      RunKgrasp({"learn", "seds", "--demos", csv.string(), "-o", (dir_ / "m.h5").string()}, dir_);
  EXPECT_EQ(o.exit_code, 1) << o.err;
  EXPECT_NE(o.err.find(csv.string() + ":2: the line is longer than"), std::string::npos) << o.err;
  EXPECT_LT(o.max_rss_kb, kMaxRssKb);
  EXPECT_FALSE(fs::exists(dir_ / "m.h5"));
}

}  // namespace
}  // namespace kg
