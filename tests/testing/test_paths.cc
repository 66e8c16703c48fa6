#include "tests/testing/test_paths.h"

#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <mutex>
#include <vector>

namespace kg::testing {

std::filesystem::path SourceDir() { return KG_SOURCE_DIR; }
std::filesystem::path SharedDir() { return KG_SHARED_DIR; }

std::filesystem::path LasaDirOrEmpty() {
  const std::filesystem::path dir = SharedDir() / "data" / "lasa";
  return std::filesystem::exists(dir / "Angle.csv") ? dir : std::filesystem::path();
}

namespace {

// Removes the folders FreshTempDir made when the test binary exits, unless
// KG_KEEP_TEST_DIRS is set (to look at what a test wrote).
class TempDirRegistry {
 public:
  void Add(const std::filesystem::path& dir) {
    std::lock_guard<std::mutex> lock(mutex_);
    dirs_.push_back(dir);
  }
  ~TempDirRegistry() {
    if (std::getenv("KG_KEEP_TEST_DIRS") != nullptr) return;
    std::error_code ec;
    for (const auto& d : dirs_) std::filesystem::remove_all(d, ec);
  }

 private:
  std::mutex mutex_;
  std::vector<std::filesystem::path> dirs_;
};

TempDirRegistry& Registry() {
  static TempDirRegistry registry;
  return registry;
}

}  // namespace

std::filesystem::path FreshTempDir(const std::string& tag) {
  static std::atomic<int> counter{0};
  const auto dir =
      std::filesystem::temp_directory_path() /
      ("kg_test_" + tag + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  Registry().Add(dir);
  return dir;
}

}  // namespace kg::testing
