#include "runtime/cloud_io/point_cloud_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "runtime/common/error.h"
#include "tests/testing/test_paths.h"

namespace kg {
namespace {

// An organised 4 x 3 cloud with two missing returns, optionally with normals.
PointCloud Organised(bool normals) {
  PointCloud c;
  c.width = 4;
  c.height = 3;
  c.points.resize(3, 12);
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-1.5f, 1.5f);
  for (int i = 0; i < 12; ++i) c.points.col(i) << u(rng), u(rng), 1.0f + u(rng);
  c.points.col(3).setConstant(std::numeric_limits<float>::quiet_NaN());
  c.points.col(8).setConstant(std::numeric_limits<float>::quiet_NaN());
  if (normals) {
    c.normals.resize(3, 12);
    for (int i = 0; i < 12; ++i) c.normals.col(i) = Eigen::Vector3f(u(rng), u(rng), 1).normalized();
  }
  return c;
}

void ExpectSame(const PointCloud& a, const PointCloud& b, float tol) {
  ASSERT_EQ(a.size(), b.size());
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.valid(i), b.valid(i)) << i;
    if (a.valid(i)) {
      EXPECT_LE((a.points.col(i) - b.points.col(i)).norm(), tol) << i;
    }
  }
  ASSERT_EQ(a.has_normals(), b.has_normals());
  for (Eigen::Index i = 0; i < a.size() && a.has_normals(); ++i) {
    if (a.valid(i)) {
      EXPECT_LE((a.normals.col(i) - b.normals.col(i)).norm(), tol) << i;
    }
  }
}

std::string ReadError(const std::filesystem::path& path, LengthUnit unit = LengthUnit::kMetres) {
  try {
    ReadPointCloud(path, unit);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// The whole file.
std::string Bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void Write(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

// KG_FUZZ_SEED overrides the fixed seed of the random tests.
unsigned Seed() {
  const char* text = std::getenv("KG_FUZZ_SEED");
  return text != nullptr ? static_cast<unsigned>(std::strtoul(text, nullptr, 10)) : 20240611u;
}

struct Case {
  const char* ext;
  bool binary;
  bool compressed;
  bool normals;
};

// Every encoding the writer has, with and without normals.
const Case kCases[] = {{".pcd", false, false, false}, {".pcd", false, false, true},
                       {".pcd", true, false, false},  {".pcd", true, false, true},
                       {".pcd", true, true, false},   {".PCD", true, true, true},
                       {".ply", false, false, false}, {".ply", false, false, true},
                       {".ply", true, false, false},  {".PLY", true, false, true}};

CloudWriteOptions OptionsOf(const Case& c) {
  CloudWriteOptions options;
  options.binary = c.binary;
  options.compressed = c.compressed;
  return options;
}

class RoundTripTest : public ::testing::TestWithParam<Case> {};

TEST_P(RoundTripTest, KeepsPointsNormalsAndOrganisationExactly) {
  const Case c = GetParam();
  const auto dir = testing::FreshTempDir("cloud_io");
  const PointCloud cloud = Organised(c.normals);
  const auto path = dir / (std::string("cloud") + c.ext);
  WritePointCloud(path, cloud, OptionsOf(c));
  const PointCloud back = ReadPointCloud(path);
  ExpectSame(cloud, back, 0.0f);
  EXPECT_EQ(back.width, 4);
  EXPECT_EQ(back.height, 3);
  // Missing returns stay missing.
  EXPECT_FALSE(back.valid(3));
  EXPECT_FALSE(back.valid(8));
  // Only the target file remains (the temporary was renamed).
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1);
}

TEST_P(RoundTripTest, KeepsAnUnorganisedCloud) {
  const Case c = GetParam();
  const auto dir = testing::FreshTempDir("cloud_io_flat");
  PointCloud cloud = Organised(c.normals);
  cloud.width = static_cast<int>(cloud.size());
  cloud.height = 1;
  cloud.points.col(3) << 1, 2, 3;
  cloud.points.col(8) << -1, -2, -3;
  const auto path = dir / (std::string("flat") + c.ext);
  WritePointCloud(path, cloud, OptionsOf(c));
  const PointCloud back = ReadPointCloud(path);
  ExpectSame(cloud, back, 0.0f);
  EXPECT_EQ(back.width, 12);
  EXPECT_EQ(back.height, 1);
}

INSTANTIATE_TEST_SUITE_P(Encodings, RoundTripTest, ::testing::ValuesIn(kCases));

TEST(PointCloudFileTest, CompressionNeedsABinaryPcd) {
  const auto dir = testing::FreshTempDir("cloud_io_compressed");
  CloudWriteOptions options;
  options.compressed = true;
  EXPECT_THROW(WritePointCloud(dir / "c.ply", Organised(false), options), ArgumentError);
  options.binary = false;
  EXPECT_THROW(WritePointCloud(dir / "c.pcd", Organised(false), options), ArgumentError);
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

TEST(PointCloudFileTest, MillimetreFiles) {
  const auto dir = testing::FreshTempDir("cloud_io_mm");
  const PointCloud cloud = Organised(false);
  CloudWriteOptions mm;
  mm.unit = LengthUnit::kMillimetres;
  WritePointCloud(dir / "mm.pcd", cloud, mm);
  // Read as metres, the coordinates are 1000 times larger; read as mm, the same.
  const PointCloud raw = ReadPointCloud(dir / "mm.pcd");
  EXPECT_NEAR(raw.points(2, 0), 1000 * cloud.points(2, 0), 1e-3);
  ExpectSame(cloud, ReadPointCloud(dir / "mm.pcd", LengthUnit::kMillimetres), 1e-6f);
  EXPECT_EQ(ParseLengthUnit("mm"), LengthUnit::kMillimetres);
  EXPECT_EQ(ParseLengthUnit("m"), LengthUnit::kMetres);
  EXPECT_FALSE(ParseLengthUnit("cm").has_value());
}

TEST(PointCloudFileTest, PcdKeepsTheSensorPose) {
  const auto dir = testing::FreshTempDir("cloud_io_pose");
  CloudWriteOptions options;
  options.unit = LengthUnit::kMillimetres;
  options.X_WS =
      MakePose(AxisAngle(Eigen::Vector3d(1, -2, 0.5), 2.2), Eigen::Vector3d(0.1, -0.2, 1.5));
  WritePointCloud(dir / "c.pcd", Organised(false), options);
  Pose X_WS = Pose::Identity();
  ReadPointCloud(dir / "c.pcd", LengthUnit::kMillimetres, &X_WS);
  EXPECT_LT((X_WS.translation() - options.X_WS.translation()).norm(), 1e-6);
  EXPECT_LT(RotationAngle(X_WS.linear(), options.X_WS.linear()), 1e-5);  // 7 digits in the header
  WritePointCloud(dir / "c.ply", Organised(false), options);
  ReadPointCloud(dir / "c.ply", LengthUnit::kMillimetres, &X_WS);
  EXPECT_TRUE(X_WS.isApprox(Pose::Identity()));
}

TEST(PointCloudFileTest, ReadErrorsNameTheFile) {
  const auto dir = testing::FreshTempDir("cloud_io_errors");
  EXPECT_NE(ReadError(dir / "none.pcd").find("none.pcd: no such point cloud file"),
            std::string::npos);
  EXPECT_NE(ReadError(dir / "cloud.xyz").find("cloud.xyz: unknown point cloud extension"),
            std::string::npos);
  std::ofstream(dir / "junk.pcd") << "this is not a point cloud\n";
  EXPECT_NE(ReadError(dir / "junk.pcd").find("junk.pcd: "), std::string::npos);
  std::ofstream(dir / "junk.ply") << "ply\nformat ascii 1.0\nelement vertex 3\nend_header\n1 2\n";
  EXPECT_NE(ReadError(dir / "junk.ply").find("junk.ply: "), std::string::npos);
  std::ofstream(dir / "xy.pcd") << "VERSION .7\nFIELDS x y\nSIZE 4 4\nTYPE F F\nCOUNT 1 1\n"
                                   "WIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\n"
                                   "DATA ascii\n1 2\n3 4\n";
  EXPECT_NE(ReadError(dir / "xy.pcd").find("xy.pcd: no 'z' field"), std::string::npos);
  std::ofstream(dir / "inf.pcd") << "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n"
                                    "COUNT 1 1 1\nWIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\n"
                                    "POINTS 2\nDATA ascii\n1 2 3\n4 inf 6\n";
  // A binary file cut short.
  WritePointCloud(dir / "cut.pcd", Organised(true));
  std::filesystem::resize_file(dir / "cut.pcd", std::filesystem::file_size(dir / "cut.pcd") - 100);
  EXPECT_NE(ReadError(dir / "cut.pcd").find("cut.pcd: "), std::string::npos);
  WritePointCloud(dir / "cut.ply", Organised(true));
  std::filesystem::resize_file(dir / "cut.ply", std::filesystem::file_size(dir / "cut.ply") - 100);
  EXPECT_NE(ReadError(dir / "cut.ply").find("cut.ply: "), std::string::npos);
  EXPECT_NE(ReadError(dir / "inf.pcd").find("inf.pcd: point 1 has an infinite coordinate"),
            std::string::npos);
}

// Every prefix of a binary file is an InputError naming the file, never a
// crash or a partial cloud. (An ASCII file cut inside its last number may
// still read: "0.25" cut to "0.2" is a number too.)
TEST(PointCloudFileTest, TruncatedFilesNameTheFile) {
  const auto dir = testing::FreshTempDir("cloud_io_cut");
  for (const Case& c : kCases) {
    const auto path = dir / (std::string("whole") + c.ext);
    WritePointCloud(path, Organised(c.normals), OptionsOf(c));
    const std::string bytes = Bytes(path);
    const auto cut = dir / (std::string("cut") + c.ext);
    const size_t last_line = bytes.rfind('\n', bytes.size() - 2);
    for (size_t size = 0; size < bytes.size(); size += 1 + size / 40) {
      Write(cut, bytes.substr(0, size));
      const std::string error = ReadError(cut);  // read every prefix: none may crash
      if (!c.binary && size > last_line) continue;
      EXPECT_EQ(error.rfind(cut.string() + ": ", 0), 0u)
          << c.ext << " cut at " << size << ": " << error;
    }
  }
}

TEST(PointCloudFileTest, HugeDeclaredSizesAreInputErrors) {
  const auto dir = testing::FreshTempDir("cloud_io_huge");
  const std::string kilobyte(1000, '\x01');
  Write(dir / "huge.pcd",
        "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1000000000000\n"
        "HEIGHT 1\nPOINTS 1000000000000\nDATA binary\n" +
            kilobyte);
  EXPECT_EQ(ReadError(dir / "huge.pcd"),
            (dir / "huge.pcd").string() +
                ": line 8: POINTS 1000000000000 is more than a cloud holds (2147483647)");
  Write(dir / "big.pcd",
        "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 100000000\n"
        "HEIGHT 1\nPOINTS 100000000\nDATA binary_compressed\n" +
            std::string("\xe8\x03\x00\x00\x00\x2d\x31\x01", 8) + kilobyte);
  EXPECT_EQ(ReadError(dir / "big.pcd"),
            (dir / "big.pcd").string() +
                ": binary_compressed data decompresses to 20000000 bytes, the header "
                "needs 100000000 points of 12 bytes");
  Write(dir / "huge.ply",
        "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000\nproperty float x\n"
        "property float y\nproperty float z\nend_header\n" +
            kilobyte);
  EXPECT_EQ(ReadError(dir / "huge.ply")
                .rfind((dir / "huge.ply").string() +
                           ": the elements (vertex 1000000000) need at least 12000000000 bytes",
                       0),
            0u);
}

TEST(PointCloudFileTest, EmptyCloudsAreInputErrors) {
  const auto dir = testing::FreshTempDir("cloud_io_empty");
  Write(dir / "empty.pcd",
        "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 0\nHEIGHT 1\n"
        "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 0\nDATA binary\n");
  EXPECT_NE(ReadError(dir / "empty.pcd")
                .find("empty.pcd: line 9: POINTS is 0: the point cloud holds no points"),
            std::string::npos);
  Write(dir / "empty.ply",
        "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\n"
        "property float z\nend_header\n");
  EXPECT_NE(ReadError(dir / "empty.ply")
                .find("empty.ply: element vertex 0: the point cloud holds no points"),
            std::string::npos);
  Write(dir / "nothing.pcd", "");
  EXPECT_NE(ReadError(dir / "nothing.pcd").find("nothing.pcd: no DATA line"), std::string::npos);
}

TEST(PointCloudFileTest, NaNPointsStayNaN) {
  const auto dir = testing::FreshTempDir("cloud_io_nan");
  Write(dir / "nan.pcd",
        "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\nHEIGHT 1\n"
        "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\nDATA ascii\n1 2 3\nnan nan nan\n4 nan 6\n");
  const PointCloud c = ReadPointCloud(dir / "nan.pcd", LengthUnit::kMillimetres);
  ASSERT_EQ(c.size(), 3);
  EXPECT_TRUE(c.valid(0));
  EXPECT_FALSE(c.points.col(1).array().isFinite().any());
  EXPECT_TRUE(std::isnan(c.points(1, 2)));
  EXPECT_FLOAT_EQ(c.points(2, 2), 0.006f);
}

// A few hundred random mutations and truncations of small files in every
// encoding: each reads or throws an InputError naming the file, nothing else.
TEST(PointCloudFileTest, MutatedFilesReadOrThrowInputError) {
  const auto dir = testing::FreshTempDir("cloud_io_fuzz");
  std::mt19937 rng(Seed());
  const char kText[] = "0123456789 -.+e\nnaFIELDSPOINTWIDTHvertex";
  int read = 0, rejected = 0;
  for (size_t k = 0; k < std::size(kCases); ++k) {
    const Case& c = kCases[k];
    const auto source = dir / (std::string("source") + c.ext);
    PointCloud cloud = Organised(c.normals);
    if (k % 2 == 1) {  // half of them unorganised
      cloud.width = static_cast<int>(cloud.size());
      cloud.height = 1;
    }
    WritePointCloud(source, cloud, OptionsOf(c));
    const std::string bytes = Bytes(source);
    const auto path = dir / (std::string("mutant") + c.ext);
    for (int trial = 0; trial < 60; ++trial) {
      std::string bad = bytes;
      // Mostly near the header, where the counts and sizes are.
      std::uniform_int_distribution<size_t> anywhere(0, bad.size() - 1);
      std::uniform_int_distribution<size_t> header(0, std::min<size_t>(bad.size() - 1, 260));
      const auto at = [&]() { return trial % 2 == 0 ? header(rng) : anywhere(rng); };
      switch (trial % 4) {
        case 0:  // random bytes
          for (int k = 0; k < 1 + trial % 5; ++k) bad[at()] = static_cast<char>(rng());
          break;
        case 1:  // plausible text: digits, signs, keywords' letters
          for (int k = 0; k < 1 + trial % 3; ++k) bad[at()] = kText[rng() % (sizeof(kText) - 1)];
          break;
        case 2:  // truncation
          bad.resize(anywhere(rng));
          break;
        default: {  // a slice removed or repeated
          const size_t from = at(), len = 1 + rng() % 16;
          if (rng() % 2 == 0) {
            bad.erase(from, len);
          } else {
            bad.insert(from, bad.substr(from, len));
          }
        }
      }
      Write(path, bad);
      try {
        ReadPointCloud(path);
        ++read;
      } catch (const InputError& e) {
        ++rejected;
        EXPECT_EQ(std::string(e.what()).rfind(path.string() + ": ", 0), 0u) << e.what();
      }
    }
  }
  EXPECT_GT(rejected, 100);
  EXPECT_GT(read, 10);
}

TEST(PointCloudFileTest, FailedWritesLeaveNoFile) {
  const auto dir = testing::FreshTempDir("cloud_io_write");
  EXPECT_THROW(WritePointCloud(dir / "empty.pcd", PointCloud{}), InputError);
  EXPECT_THROW(WritePointCloud(dir / "cloud.txt", Organised(false)), InputError);
  EXPECT_THROW(WritePointCloud(dir / "no_folder" / "c.pcd", Organised(false)), InputError);
  PointCloud bad = Organised(false);
  bad.width = 5;
  EXPECT_THROW(WritePointCloud(dir / "bad.pcd", bad), InputError);
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

}  // namespace
}  // namespace kg
