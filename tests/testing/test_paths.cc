#include "tests/testing/test_paths.h"

#include <atomic>
#include <random>

#include <unistd.h>

namespace kg::testing {

std::filesystem::path SourceDir() { return KG_SOURCE_DIR; }
std::filesystem::path SharedDir() { return KG_SHARED_DIR; }

std::filesystem::path LasaDirOrEmpty() {
  const std::filesystem::path dir = SharedDir() / "data" / "lasa";
  return std::filesystem::exists(dir / "Angle.csv") ? dir : std::filesystem::path();
}

std::filesystem::path FreshTempDir(const std::string& tag) {
  static std::atomic<int> counter{0};
  const auto dir = std::filesystem::temp_directory_path() /
                   ("kg_test_" + tag + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace kg::testing
