// Atomic writes: the target appears whole or not at all, an old target
// survives a failed write, and no temporary is left behind.

#include "runtime/common/atomic_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "runtime/common/error.h"
#include "tests/testing/test_paths.h"

namespace kg {
namespace {

namespace fs = std::filesystem;

std::string ReadAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int EntriesIn(const fs::path& dir) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.exists() ? 1 : 0;
  return n;
}

TEST(AtomicFile, WritesTheTextAndLeavesOnlyTheTarget) {
  const fs::path dir = testing::FreshTempDir("atomic_write");
  const fs::path file = dir / "a.json";
  WriteFileAtomically(file, "{\"x\": 1}\n");
  EXPECT_EQ(ReadAll(file), "{\"x\": 1}\n");
  WriteFileAtomically(file, "second");
  EXPECT_EQ(ReadAll(file), "second");
  EXPECT_EQ(EntriesIn(dir), 1);
}

TEST(AtomicFile, TheTemporaryKeepsTheExtension) {
  const fs::path dir = testing::FreshTempDir("atomic_ext");
  fs::path seen;
  WriteAtomically(dir / "cloud.pcd", [&](const fs::path& tmp) {
    seen = tmp;
    std::ofstream(tmp) << "x";
  });
  EXPECT_EQ(seen.extension(), ".pcd");
  EXPECT_EQ(seen.parent_path(), dir);
  EXPECT_TRUE(fs::exists(dir / "cloud.pcd"));
  EXPECT_FALSE(fs::exists(seen));
}

TEST(AtomicFile, AFailedWriteKeepsTheOldFileAndRemovesTheTemporary) {
  const fs::path dir = testing::FreshTempDir("atomic_fail");
  const fs::path file = dir / "mesh.obj";
  WriteFileAtomically(file, "old");
  EXPECT_THROW(WriteStreamAtomically(file,
                                     [](std::ostream& out) {
                                       out << "half";
                                       throw std::runtime_error("writer failed");
                                     }),
               std::runtime_error);
  EXPECT_EQ(ReadAll(file), "old");
  EXPECT_EQ(EntriesIn(dir), 1);
}

TEST(AtomicFile, AWriterThatCreatesNothingIsAnErrorNamingTheFile) {
  const fs::path dir = testing::FreshTempDir("atomic_nothing");
  const fs::path file = dir / "figure.png";
  try {
    WriteAtomically(file, [](const fs::path&) {});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(EntriesIn(dir), 0);
}

TEST(AtomicFile, AMissingFolderIsAnErrorNamingTheFile) {
  const fs::path file = testing::FreshTempDir("atomic_missing") / "no_such_folder" / "a.txt";
  try {
    WriteFileAtomically(file, "text");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(file));
}

// Temporaries of writers that were killed (their process is gone) go when the
// next write to the same target starts; a live writer's stays.
TEST(AtomicFile, TheNextWriteRemovesTemporariesOfDeadWriters) {
  const fs::path dir = testing::FreshTempDir("atomic_stale");
  const fs::path file = dir / "scene.json";
  const std::string live = "scene.json.tmp." + std::to_string(::getppid()) + ".json";
  for (const std::string name : {"scene.json.tmp.2147483646.json", "scene.json.tmp.2147483645",
                                 live.c_str(), "scene.json.tmpx", "other.json.tmp.2147483646"}) {
    std::ofstream(dir / name) << "partial";
  }
  WriteFileAtomically(file, "new");
  EXPECT_EQ(ReadAll(file), "new");
  EXPECT_FALSE(fs::exists(dir / "scene.json.tmp.2147483646.json"));
  EXPECT_FALSE(fs::exists(dir / "scene.json.tmp.2147483645"));
  EXPECT_TRUE(fs::exists(dir / live));
  EXPECT_TRUE(fs::exists(dir / "scene.json.tmpx"));
  EXPECT_TRUE(fs::exists(dir / "other.json.tmp.2147483646"));
}

}  // namespace
}  // namespace kg
