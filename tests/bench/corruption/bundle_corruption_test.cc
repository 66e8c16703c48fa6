#include "bench/corruption/bundle_corruption.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "learn/bundle_compiler/bundle_compiler.h"
#include "runtime/common/error.h"
#include "tests/testing/test_paths.h"

namespace kg {
namespace {

namespace fs = std::filesystem;

TEST(BundleCorruptionTest, EveryCorruptedCopyOfARealBundleIsRefused) {
  const fs::path dir = testing::FreshTempDir("bundle_corruption");
  const fs::path bundle = dir / "soda_can.h5";
  const BundleCompilerOptions defaults;
  CompileBundle(BundleSource::Kitchenware("soda_can", testing::SourceDir() / "demos"), defaults,
                bundle);
  BundleCorruptionOptions o;
  o.bundles = {bundle};
  o.flips = 60;
  o.truncations = 20;
  int calls = 0;
  const BundleCorruptionResult r = RunBundleCorruption(o, [&](int, int) { ++calls; });
  EXPECT_EQ(calls, 80);
  ASSERT_EQ(r.rows.size(), 1u);
  EXPECT_EQ(r.rows[0].bytes, static_cast<std::int64_t>(fs::file_size(bundle)));
  EXPECT_EQ(r.rows[0].flips.tried, 60);
  EXPECT_EQ(r.rows[0].truncations.tried, 20);
  const CorruptionCounts t = r.Total();
  EXPECT_EQ(t.refused, 80);
  EXPECT_EQ(t.accepted + t.errored + t.crashed + t.hung, 0);
  EXPECT_TRUE(r.Clean());
  EXPECT_EQ(BundleCorruptionJson(r)["summary"]["refused"], 80);
  EXPECT_TRUE(fs::exists(bundle)) << "the original must stay untouched";
}

TEST(BundleCorruptionTest, ABundleThatDoesNotLoadAsItIsIsAnError) {
  const fs::path dir = testing::FreshTempDir("bundle_corruption_bad");
  const fs::path junk = dir / "junk.h5";
  std::ofstream(junk) << "not a bundle";
  BundleCorruptionOptions o;
  o.bundles = {junk};
  try {
    RunBundleCorruption(o);
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("does not load as it is"), std::string::npos) << e.what();
  }
  o.bundles.clear();
  EXPECT_THROW(RunBundleCorruption(o), ArgumentError);
}

}  // namespace
}  // namespace kg
