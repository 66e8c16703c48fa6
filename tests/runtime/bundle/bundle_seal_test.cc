#include "runtime/bundle/bundle_seal.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "runtime/bundle/bundle_reader.h"
#include "runtime/bundle/bundle_sections.h"
#include "runtime/bundle/bundle_writer.h"
#include "runtime/bundle/h5.h"
#include "runtime/common/error.h"
#include "runtime/common/file_bytes.h"
#include "tests/testing/test_paths.h"

namespace kg {
namespace {

namespace fs = std::filesystem;

void WriteBytes(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary | std::ios::trunc) << bytes;
}

// The message of the InputError VerifyBundleSeal throws, or "" when it accepts.
std::string Refusal(const fs::path& p) {
  try {
    VerifyBundleSeal(p);
    return "";
  } catch (const InputError& e) {
    return e.what();
  }
}

class BundleSealTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::FreshTempDir("bundle_seal");
    bundle_ = dir_ / "b.h5";
    BundleMeta meta;
    meta.name = "b";
    meta.source_hash = "0123456789abcdef";
    BundleWriter w(bundle_, meta);
    h5::Group g = w.CreateSection(kGraspSection);
    g.WriteMatrix<double>("poses", Eigen::MatrixXd::Random(8, 7));
    g.SetAttr("count", std::int64_t{8});
    w.Commit();
    bytes_ = ReadFileBytes(bundle_);
  }
  fs::path dir_, bundle_;
  std::string bytes_;
};

TEST_F(BundleSealTest, WriterSealsAndReaderAccepts) {
  EXPECT_EQ(bytes_.substr(0, 14), "kgrasp-bundle\n");
  EXPECT_GT(bytes_.size(), 2000u);  // the HDF5 structure is there to be corrupted
  EXPECT_EQ(Refusal(bundle_), "");
  EXPECT_EQ(BundleReader(bundle_).meta().name, "b");
}

// Every byte of a small bundle (user block, HDF5 superblock, object headers,
// heaps, raw data) changed in turn, in place: each copy is refused by the seal
// before HDF5 sees it.
TEST_F(BundleSealTest, EverySingleByteChangeIsRefused) {
  const fs::path copy = dir_ / "copy.h5";
  WriteBytes(copy, bytes_);
  std::fstream f(copy, std::ios::binary | std::ios::in | std::ios::out);
  for (std::size_t i = 0; i < bytes_.size(); ++i) {
    const char changed = static_cast<char>(bytes_[i] ^ static_cast<char>(1 + i % 255));
    f.seekp(static_cast<std::streamoff>(i)).put(changed).flush();
    const std::string why = Refusal(copy);
    f.seekp(static_cast<std::streamoff>(i)).put(bytes_[i]).flush();
    ASSERT_NE(why, "") << "byte " << i << " changed and accepted";
    ASSERT_NE(why.find(copy.string()), std::string::npos) << why;
  }
  EXPECT_EQ(Refusal(copy), "");
}

TEST_F(BundleSealTest, TruncatedAndExtendedCopiesAreRefusedWithTheReason) {
  const fs::path copy = dir_ / "copy.h5";
  for (std::size_t n = 0; n < bytes_.size(); n += 37) {
    WriteBytes(copy, bytes_.substr(0, n));
    const std::string why = Refusal(copy);
    ASSERT_NE(why, "") << "truncated to " << n << " and accepted";
    if (n >= static_cast<std::size_t>(kBundleSealBytes)) {
      EXPECT_NE(why.find("truncated"), std::string::npos) << why;
    }
  }
  WriteBytes(copy, bytes_ + "x");
  EXPECT_NE(Refusal(copy).find("longer than written"), std::string::npos);
}

TEST_F(BundleSealTest, UnsealedHdf5IsRefusedBeforeHdf5ParsesIt) {
  const fs::path plain = dir_ / "plain.h5";
  {
    h5::File f = h5::File::Create(plain.string());
    f.Root().CreateGroup("meta");
    f.Close();
  }
  EXPECT_NE(Refusal(plain).find("not a sealed kgrasp bundle"), std::string::npos);
  EXPECT_THROW(BundleReader{plain}, InputError);
  EXPECT_NE(Refusal(dir_ / "missing.h5").find("no such file"), std::string::npos);
}

TEST_F(BundleSealTest, SealingAShortFileIsAnError) {
  const fs::path tiny = dir_ / "tiny.h5";
  WriteBytes(tiny, "abc");
  EXPECT_THROW(SealBundleFile(tiny), InputError);
}

}  // namespace
}  // namespace kg
