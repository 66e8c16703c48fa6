#include "runtime/cloud_io/pcd_format.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "runtime/cloud_io/lzf.h"
#include "runtime/cloud_io/scalar_type.h"
#include "runtime/common/error.h"

namespace kg {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

PointCloud Decode(const std::string& bytes, PcdViewpoint* viewpoint = nullptr) {
  PcdViewpoint unused;
  return DecodePcd(bytes, "c.pcd", viewpoint != nullptr ? viewpoint : &unused);
}

// The message DecodePcd throws for `bytes` ("" when it reads).
std::string ErrorOf(const std::string& bytes) {
  try {
    Decode(bytes);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Bytes of `values` stored as `T`, little-endian.
template <typename T>
std::string Raw(std::initializer_list<double> values) {
  std::string out;
  for (double v : values) StoreRaw(static_cast<T>(v), true, &out);
  return out;
}

const char* const kHeader07 = "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\n";

TEST(PcdFormatTest, ReadsVersion05WithoutVersionOrCount) {
  const PointCloud c = Decode(
      "# .PCD v.5 - Point Cloud Data file format\n#\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n"
      "WIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n0.053026 0.11349 0.077131\n-1e-3 +2 3.5e+01\n");
  ASSERT_EQ(c.size(), 2);
  EXPECT_EQ(c.points(0, 0), 0.053026f);
  EXPECT_EQ(c.points(2, 0), 0.077131f);
  EXPECT_EQ(c.points(0, 1), -1e-3f);
  EXPECT_EQ(c.points(1, 1), 2.0f);
  EXPECT_EQ(c.points(2, 1), 35.0f);
  EXPECT_EQ(c.width, 2);
  EXPECT_EQ(c.height, 1);
  EXPECT_FALSE(c.has_normals());
}

TEST(PcdFormatTest, OldFilesWithoutWidthAndHeightAreOneRow) {
  const PointCloud c =
      Decode("COLUMNS x y z\nSIZE 4 4 4\nTYPE F F F\nPOINTS 3\nDATA ascii\n1 2 3\n4 5 6\r\n7 8 9");
  ASSERT_EQ(c.size(), 3);
  EXPECT_EQ(c.width, 3);
  EXPECT_EQ(c.height, 1);
  EXPECT_EQ(c.points(2, 2), 9.0f);
}

TEST(PcdFormatTest, SkipsExtraFieldsInAsciiByCount) {
  // rgb, a 3-value descriptor and padding before the coordinates.
  const PointCloud c =
      Decode(std::string(kHeader07) +
             "FIELDS rgb fpfh _ x y z normal_x normal_y normal_z curvature\n"
             "SIZE 4 4 1 8 8 8 4 4 4 4\nTYPE U F U F F F F F F F\nCOUNT 1 3 4 1 1 1 1 1 1 1\n"
             "WIDTH 2\nHEIGHT 1\nVIEWPOINT 1 2 3 0 1 0 0\nPOINTS 2\nDATA ascii\n"
             "4278190335 1 2 3 0 0 0 0 0.5 0.25 0.125 0 0 1 0.01\n"
             "0 0 0 0 0 0 0 0 nan nan nan 1 0 0 0.5\n");
  ASSERT_EQ(c.size(), 2);
  EXPECT_EQ(c.points.col(0), Eigen::Vector3f(0.5f, 0.25f, 0.125f));
  EXPECT_TRUE(std::isnan(c.points(0, 1)) && std::isnan(c.points(2, 1)));
  ASSERT_TRUE(c.has_normals());
  EXPECT_EQ(c.normals.col(0), Eigen::Vector3f(0, 0, 1));
  EXPECT_EQ(c.normals.col(1), Eigen::Vector3f(1, 0, 0));
}

TEST(PcdFormatTest, BinaryKeepsPaddingAndOrganisation) {
  // x y z _ (4 bytes of padding) rgba, as PCL writes PointXYZRGBA, 2 x 2.
  std::string data;
  for (int i = 0; i < 4; ++i) {
    data += Raw<float>({i == 2 ? kNaN : 1.0 * i, 2.0 * i, 3.0 * i}) + "PADD" +
            Raw<uint32_t>({0xffffffffu});
  }
  PcdViewpoint viewpoint;
  const PointCloud c =
      Decode(std::string(kHeader07) +
                 "FIELDS x y z _ rgba\nSIZE 4 4 4 1 4\nTYPE F F F U U\nCOUNT 1 1 1 4 1\n"
                 "WIDTH 2\nHEIGHT 2\nVIEWPOINT 0.5 -1 2 0 1 0 0\nPOINTS 4\nDATA binary\n" +
                 data + "trailing bytes are ignored",
             &viewpoint);
  ASSERT_EQ(c.size(), 4);
  EXPECT_EQ(c.width, 2);
  EXPECT_EQ(c.height, 2);
  EXPECT_EQ(c.points.col(3), Eigen::Vector3f(3, 6, 9));
  EXPECT_TRUE(std::isnan(c.points(0, 2)));
  EXPECT_EQ(viewpoint.origin, Eigen::Vector3f(0.5f, -1, 2));
  EXPECT_EQ(viewpoint.orientation.coeffs(), Eigen::Quaternionf(0, 1, 0, 0).coeffs());
}

TEST(PcdFormatTest, BinaryReadsDoublesAndSkipsEveryIntegerSize) {
  std::string data;
  for (int i = 0; i < 3; ++i) {
    data += Raw<int8_t>({-1}) + Raw<double>({0.1 * i}) + Raw<uint16_t>({7}) +
            Raw<double>({-0.2 * i, 1e-3}) + Raw<int64_t>({-5, 6});
  }
  const PointCloud c = Decode(
      std::string(kHeader07) +
      "FIELDS label x ring y z stamp\nSIZE 1 8 2 8 8 8\nTYPE I F U F F I\nCOUNT 1 1 1 1 1 2\n"
      "WIDTH 3\nHEIGHT 1\nPOINTS 3\nDATA binary\n" +
      data);
  ASSERT_EQ(c.size(), 3);
  EXPECT_EQ(c.points.col(2), Eigen::Vector3f(0.2f, -0.4f, 1e-3f));
}

TEST(PcdFormatTest, CompressedStoresFieldsColumnByColumnWithoutPadding) {
  // Columns: x[3] y[3] z[3] intensity[3] (the '_' field takes no bytes).
  const std::string columns =
      Raw<float>({1, 2, kNaN, 10, 20, 30, 100, 200, 300}) + Raw<uint16_t>({5, 6, 7});
  const std::string packed = LzfCompress(columns);
  const std::string file =
      std::string(kHeader07) +
      "FIELDS x y z _ intensity\nSIZE 4 4 4 1 2\nTYPE F F F U U\nCOUNT 1 1 1 4 1\n"
      "WIDTH 3\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\nDATA binary_compressed\n" +
      Raw<uint32_t>({static_cast<double>(packed.size()), static_cast<double>(columns.size())}) +
      packed;
  const PointCloud c = Decode(file);
  ASSERT_EQ(c.size(), 3);
  EXPECT_EQ(c.points.col(1), Eigen::Vector3f(2, 20, 200));
  EXPECT_TRUE(std::isnan(c.points(0, 2)));
  EXPECT_EQ(c.points(2, 2), 300.0f);
}

class PcdEncodingTest : public ::testing::TestWithParam<PcdEncoding> {};

TEST_P(PcdEncodingTest, RoundTripsExactlyWithNaNs) {
  PointCloud cloud;
  cloud.width = 5;
  cloud.height = 2;
  cloud.points.resize(3, 10);
  cloud.normals.resize(3, 10);
  for (int i = 0; i < 10; ++i) {
    cloud.points.col(i) << 0.1f * i, -1.0f / (i + 3), 1e-7f * i;
    cloud.normals.col(i) << 1, 0.5f * i, -0.3f;
  }
  cloud.points.col(4).setConstant(kNaN);
  PcdViewpoint viewpoint;
  viewpoint.origin << 0.1f, 0.2f, 0.3f;
  viewpoint.orientation = Eigen::Quaternionf(0.5f, -0.5f, 0.5f, 0.5f);
  const std::string file = EncodePcd(cloud, 1000.0f, GetParam(), viewpoint, "c.pcd");
  PcdViewpoint back_viewpoint;
  const PointCloud back = Decode(file, &back_viewpoint);
  ASSERT_EQ(back.size(), 10);
  EXPECT_EQ(back.width, 5);
  EXPECT_EQ(back.height, 2);
  for (int i = 0; i < 10; ++i) {
    for (int a = 0; a < 3; ++a) {
      const float want = cloud.points(a, i) * 1000.0f;
      if (std::isnan(want)) {
        EXPECT_TRUE(std::isnan(back.points(a, i)));
      } else {
        EXPECT_EQ(back.points(a, i), want) << i;
      }
      EXPECT_EQ(back.normals(a, i), cloud.normals(a, i)) << i;
    }
  }
  EXPECT_EQ(back_viewpoint.origin, viewpoint.origin);
  EXPECT_EQ(back_viewpoint.orientation.coeffs(), viewpoint.orientation.coeffs());
}

INSTANTIATE_TEST_SUITE_P(Encodings, PcdEncodingTest,
                         ::testing::Values(PcdEncoding::kAscii, PcdEncoding::kBinary,
                                           PcdEncoding::kBinaryCompressed));

const char* const kXyz = "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n";

TEST(PcdFormatTest, HeaderErrorsNameTheLine) {
  EXPECT_EQ(ErrorOf("VERSION 0.7\nFIELDS x y z\nSIZE 4 4\nTYPE F F F\nWIDTH 1\nPOINTS 1\nDATA "
                    "ascii\n1 2 3\n"),
            "c.pcd: line 3: SIZE has 2 values for 3 FIELDS");
  EXPECT_EQ(ErrorOf("VERSION 0.8\n"),
            "c.pcd: line 1: VERSION '0.8' is not supported (expected 0.5, 0.6 or 0.7)");
  EXPECT_EQ(ErrorOf("FIELDS x y z\nSIZE 4 4 3\nTYPE F F F\nPOINTS 1\nDATA ascii\n1 2 3\n"),
            "c.pcd: line 2: SIZE of field 'z' is '3', expected 1, 2, 4 or 8");
  EXPECT_EQ(ErrorOf("FIELDS x y z\nSIZE 4 4 4\nTYPE F F D\nPOINTS 1\nDATA ascii\n1 2 3\n"),
            "c.pcd: line 3: TYPE of field 'z' is 'D', expected F, I or U");
  EXPECT_EQ(ErrorOf("FIELDS x y z\nSIZE 4 4 2\nTYPE F F F\nPOINTS 1\nDATA ascii\n1 2 3\n"),
            "c.pcd: line 3: field 'z' is TYPE F of SIZE 2 (F takes 4 or 8)");
  EXPECT_EQ(ErrorOf(std::string(kXyz) + "COUNT 1 1 1\n"), "c.pcd: line 5: COUNT repeats line 4");
  EXPECT_EQ(ErrorOf(std::string(kXyz) + "WIDTH 2\nHEIGHT 2\nPOINTS 3\nDATA ascii\n"),
            "c.pcd: line 7: POINTS 3 is not WIDTH 2 x HEIGHT 2");
  EXPECT_EQ(ErrorOf(std::string(kXyz) + "WIDTH 1\nPOINTS 1\nDATA text\n1 2 3\n"),
            "c.pcd: line 7: DATA 'text' is not ascii, binary or binary_compressed");
  EXPECT_EQ(ErrorOf(std::string(kXyz) + "VIEWPOINT 0 0 0 1 0 0\nPOINTS 1\nDATA ascii\n1 2 3\n"),
            "c.pcd: line 5: VIEWPOINT takes 7 values (tx ty tz qw qx qy qz), found 6");
  EXPECT_EQ(ErrorOf(std::string(kXyz) + "WIDTH 1\nPOINTS one\n"),
            "c.pcd: line 6: POINTS 'one' is not a count");
  EXPECT_EQ(ErrorOf(std::string(kXyz) + "WIDTH 1\nPOINTS 1\n"),
            "c.pcd: no DATA line: not a PCD file, or its header is cut short");
  EXPECT_EQ(ErrorOf("ply\nformat ascii 1.0\n"),
            "c.pcd: line 1: unknown header line 'ply' (not a PCD file?)");
  EXPECT_EQ(ErrorOf(""), "c.pcd: no DATA line: not a PCD file, or its header is cut short");
  EXPECT_EQ(ErrorOf("FIELDS x y z\nTYPE F F F\nPOINTS 1\nDATA ascii\n1 2 3\n"),
            "c.pcd: no SIZE line in the header");
  EXPECT_EQ(
      ErrorOf("FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 0 1\nPOINTS 1\nDATA ascii\n1 2 3\n"),
      "c.pcd: line 4: COUNT of field 'y' is '0', expected 1 or more");
}

TEST(PcdFormatTest, FieldErrorsNameTheField) {
  EXPECT_EQ(ErrorOf("FIELDS x y\nSIZE 4 4\nTYPE F F\nPOINTS 1\nDATA ascii\n1 2\n"),
            "c.pcd: no 'z' field in the point cloud");
  EXPECT_EQ(ErrorOf("FIELDS x y z x\nSIZE 4 4 4 4\nTYPE F F F F\nPOINTS 1\nDATA ascii\n1 2 3 4\n"),
            "c.pcd: field 'x' appears twice in FIELDS");
  EXPECT_EQ(ErrorOf("FIELDS x y z\nSIZE 4 4 4\nTYPE F U F\nPOINTS 1\nDATA ascii\n1 2 3\n"),
            "c.pcd: field 'y' is TYPE U SIZE 4 COUNT 1; x, y, z and the normals must be F 4 or F 8 "
            "with COUNT 1");
  EXPECT_EQ(
      ErrorOf("FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 2\nPOINTS 1\nDATA ascii\n1 2 3 4\n"),
      "c.pcd: field 'z' is TYPE F SIZE 4 COUNT 2; x, y, z and the normals must be F 4 or F 8 with "
      "COUNT 1");
}

TEST(PcdFormatTest, AsciiDataErrorsNameTheLine) {
  const std::string head = std::string(kXyz) + "WIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n";
  // (Blank lines after the data keep these files above the 2 bytes a value
  // that the size check asks for.)
  EXPECT_EQ(ErrorOf(head + "1 2 3\n4 5\n\n"), "c.pcd: line 10: 2 values, the FIELDS take 3");
  EXPECT_EQ(ErrorOf(head + "1 2 3\n4 five 6\n"),
            "c.pcd: line 10: field 'y': 'five' is not a number");
  EXPECT_EQ(ErrorOf(head + "1 2 3\n4 1e39 6\n"),
            "c.pcd: line 10: field 'y': '1e39' is not a number");
  EXPECT_EQ(ErrorOf(head + "1 2 3\n\n\n\n\n\n"),
            "c.pcd: only 1 of POINTS 2 data lines (the file is cut short?)");
  EXPECT_EQ(ErrorOf(head + "1 2 3\n4\n"),
            "c.pcd: 8 bytes of ASCII data cannot hold POINTS 2 of 3 values each: the file is cut "
            "short or POINTS is "
            "wrong");
  EXPECT_EQ(ErrorOf(head + "1 2 3\n4 5 6\n\n7 8 9\n"),
            "c.pcd: line 12: more data lines than POINTS 2");
  EXPECT_EQ(ErrorOf(head + "1 2 3\n4 5 6\n\n  \n"), "");
  EXPECT_EQ(Decode(head + "1 2 3\n4 5 1e-45\n").points(2, 1), 1e-45f);  // subnormal
}

TEST(PcdFormatTest, HugeDeclaredSizesFailBeforeAllocating) {
  const std::string filler(1000, ' ');
  for (const char* data : {"ascii", "binary", "binary_compressed"}) {
    const std::string error =
        ErrorOf(std::string(kXyz) + "WIDTH 1000000000\nHEIGHT 1000\nPOINTS 1000000000000\nDATA " +
                data + "\n" + filler);
    EXPECT_EQ(error, "c.pcd: line 7: POINTS 1000000000000 is more than a cloud holds (2147483647)")
        << data;
  }
  const std::string head =
      std::string(kXyz) + "WIDTH 2000000000\nHEIGHT 1\nPOINTS 2000000000\nDATA ";
  EXPECT_EQ(ErrorOf(head + "ascii\n" + filler),
            "c.pcd: 1000 bytes of ASCII data cannot hold POINTS 2000000000 of 3 values each: the "
            "file is cut short "
            "or POINTS is wrong");
  EXPECT_EQ(ErrorOf(head + "binary\n" + filler),
            "c.pcd: 1000 bytes of binary data, POINTS 2000000000 of 12 bytes need more: the file "
            "is cut short or "
            "POINTS is wrong");
  // Sizes that agree with POINTS but cannot come from the compressed bytes.
  EXPECT_EQ(
      ErrorOf(std::string(kXyz) + "WIDTH 300000000\nPOINTS 300000000\nDATA binary_compressed\n" +
              Raw<uint32_t>({100, 3600000000.0}) + std::string(100, '\0')),
      "c.pcd: 100 bytes of binary_compressed data cannot decompress to 3600000000 (corrupt sizes)");
  EXPECT_EQ(
      ErrorOf(std::string(kXyz) + "WIDTH 1\nPOINTS 1\nDATA binary_compressed\n" +
              Raw<uint32_t>({5000, 12})),
      "c.pcd: binary_compressed data of 5000 bytes, the file holds 0 after the sizes (cut short?)");
  EXPECT_EQ(ErrorOf(std::string(kXyz) + "WIDTH 1\nPOINTS 1\nDATA binary_compressed\n" +
                    Raw<uint32_t>({0, 16})),
            "c.pcd: binary_compressed data decompresses to 16 bytes, the header needs 1 points of "
            "12 bytes");
  EXPECT_EQ(ErrorOf(std::string(kXyz) + "WIDTH 1\nPOINTS 1\nDATA binary_compressed\n" +
                    Raw<uint32_t>({2, 12}) + std::string("\x20\x00", 2)),
            "c.pcd: binary_compressed data is corrupt: a back-reference before the start of the "
            "output at "
            "compressed byte 2");
  EXPECT_EQ(ErrorOf(std::string(kXyz) + "WIDTH 1\nPOINTS 1\nDATA binary_compressed\n\x01"),
            "c.pcd: binary_compressed data without its two sizes (the file is cut short)");
}

TEST(PcdFormatTest, EmptyCloudsAreErrors) {
  EXPECT_EQ(ErrorOf(std::string(kXyz) + "WIDTH 0\nHEIGHT 1\nPOINTS 0\nDATA ascii\n"),
            "c.pcd: line 7: POINTS is 0: the point cloud holds no points");
  EXPECT_EQ(ErrorOf(std::string(kXyz) + "WIDTH 0\nHEIGHT 0\nPOINTS 0\nDATA binary\n"),
            "c.pcd: line 7: POINTS is 0: the point cloud holds no points");
}

}  // namespace
}  // namespace kg
