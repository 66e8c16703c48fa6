#pragma once
// Paths tests use: the source tree, ../shared, and a fresh temporary folder.

#include <filesystem>
#include <string>

namespace kg::testing {

// The repository root (compiled in).
std::filesystem::path SourceDir();
// ../shared next to the repository (may be absent on a user's machine).
std::filesystem::path SharedDir();
// The LASA data folder, or an empty path when it is absent.
std::filesystem::path LasaDirOrEmpty();
// A new empty folder under the system temp dir, unique to this test; removed
// when the test binary exits unless the environment sets KG_KEEP_TEST_DIRS.
std::filesystem::path FreshTempDir(const std::string& tag);

}  // namespace kg::testing
