#include "runtime/cloud_io/ply_format.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "runtime/cloud_io/scalar_type.h"
#include "runtime/common/error.h"

namespace kg {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

PointCloud Decode(const std::string& bytes) { return DecodePly(bytes, "c.ply"); }

// The message DecodePly throws for `bytes` ("" when it reads).
std::string ErrorOf(const std::string& bytes) {
  try {
    Decode(bytes);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Bytes of `values` stored as `T` in the given byte order.
template <typename T>
std::string Raw(bool little, std::initializer_list<double> values) {
  std::string out;
  for (double v : values) StoreRaw(static_cast<T>(v), little, &out);
  return out;
}

// A mesh as scanners and mesh tools write it: texture coordinates between
// the coordinates and the normals, colours, then faces and an edge list.
std::string MeshHeader(const char* format) {
  return std::string("ply\nformat ") + format +
         " 1.0\ncomment a mesh\nelement vertex 3\nproperty double x\nproperty double y\nproperty "
         "double z\n"
         "property float s\nproperty float t\nproperty float nx\nproperty float ny\nproperty float "
         "nz\n"
         "property uchar red\nproperty uchar green\nproperty uchar blue\n"
         "element face 2\nproperty list uchar int vertex_indices\nproperty int flags\n"
         "element edge 1\nproperty list ushort short path\nend_header\n";
}

void ExpectMesh(const PointCloud& c) {
  ASSERT_EQ(c.size(), 3);
  EXPECT_EQ(c.width, 3);
  EXPECT_EQ(c.height, 1);
  EXPECT_EQ(c.points.col(0), Eigen::Vector3f(0.5f, -1.25f, 2));
  EXPECT_EQ(c.points.col(2), Eigen::Vector3f(3, 4, 5));
  ASSERT_TRUE(c.has_normals());
  EXPECT_EQ(c.normals.col(1), Eigen::Vector3f(0, 1, 0));
}

TEST(PlyFormatTest, AsciiMeshSkipsTextureColoursFacesAndLists) {
  ExpectMesh(Decode(MeshHeader("ascii") + "0.5 -1.25 2 0.1 0.2 0 0 1 255 0 0\n"
                                          "1 1 1 0.3 0.4 0 1 0 0 255 0\r\n"
                                          "3 4 5 0.5 0.6 1 0 0 0 0 255\n"
                                          "3 0 1 2 7\n"
                                          "4 0 1 2 1 0\n"
                                          "2 -1 5\n\n"));
}

TEST(PlyFormatTest, BinaryMeshInBothByteOrders) {
  for (bool little : {true, false}) {
    std::string data;
    const double xyz[3][3] = {{0.5, -1.25, 2}, {1, 1, 1}, {3, 4, 5}};
    const float n[3][3] = {{0, 0, 1}, {0, 1, 0}, {1, 0, 0}};
    for (int i = 0; i < 3; ++i) {
      data += Raw<double>(little, {xyz[i][0], xyz[i][1], xyz[i][2]}) +
              Raw<float>(little, {0.1, 0.2}) + Raw<float>(little, {n[i][0], n[i][1], n[i][2]}) +
              Raw<uint8_t>(little, {1, 2, 3});
    }
    data += Raw<uint8_t>(little, {3}) + Raw<int32_t>(little, {0, 1, 2}) + Raw<int32_t>(little, {7});
    data += Raw<uint8_t>(little, {0}) + Raw<int32_t>(little, {0});
    data += Raw<uint16_t>(little, {2}) + Raw<int16_t>(little, {-1, 5});
    const std::string header = MeshHeader(little ? "binary_little_endian" : "binary_big_endian");
    ExpectMesh(Decode(header + data));
    // Cut anywhere inside the data: an error saying so, never a crash.
    for (size_t cut = header.size(); cut < header.size() + data.size(); ++cut) {
      EXPECT_NE(ErrorOf((header + data).substr(0, cut)).find("cut short"), std::string::npos)
          << cut;
    }
  }
}

class PlyEncodingTest : public ::testing::TestWithParam<PlyEncoding> {};

TEST_P(PlyEncodingTest, RoundTripsAnOrganisedCloudThroughTheRangeGrid) {
  PointCloud cloud;
  cloud.width = 4;
  cloud.height = 3;
  cloud.points.resize(3, 12);
  cloud.normals.resize(3, 12);
  for (int i = 0; i < 12; ++i) {
    cloud.points.col(i) << 0.1f * i, -1.0f / (i + 3), 1e-7f * i;
    cloud.normals.col(i) << 1, 0.5f * i, -0.3f;
  }
  cloud.points.col(0).setConstant(kNaN);
  cloud.points.col(7).setConstant(kNaN);
  const PointCloud back = Decode(EncodePly(cloud, 1000.0f, GetParam()));
  ASSERT_EQ(back.size(), 12);
  EXPECT_EQ(back.width, 4);
  EXPECT_EQ(back.height, 3);
  ASSERT_TRUE(back.has_normals());
  for (int i = 0; i < 12; ++i) {
    if (i == 0 || i == 7) {
      EXPECT_FALSE(back.points.col(i).array().isFinite().any()) << i;
      EXPECT_FALSE(back.normals.col(i).array().isFinite().any()) << i;
      continue;
    }
    for (int a = 0; a < 3; ++a) {
      EXPECT_EQ(back.points(a, i), cloud.points(a, i) * 1000.0f) << i;
      EXPECT_EQ(back.normals(a, i), cloud.normals(a, i)) << i;
    }
  }
}

TEST_P(PlyEncodingTest, RoundTripsAnUnorganisedCloudAsIs) {
  PointCloud cloud;
  cloud.points.resize(3, 5);
  for (int i = 0; i < 5; ++i) cloud.points.col(i) << i, -2.5f * i, 1.0f / 3;
  cloud.width = 5;
  const PointCloud back = Decode(EncodePly(cloud, 1.0f, GetParam()));
  EXPECT_EQ(back.points, cloud.points);
  EXPECT_EQ(back.width, 5);
  EXPECT_EQ(back.height, 1);
  EXPECT_FALSE(back.has_normals());
}

INSTANTIATE_TEST_SUITE_P(Encodings, PlyEncodingTest,
                         ::testing::Values(PlyEncoding::kAscii, PlyEncoding::kBinaryLittleEndian,
                                           PlyEncoding::kBinaryBigEndian));

TEST(PlyFormatTest, NumColsAndNumRowsWithoutARangeGrid) {
  const std::string head =
      "ply\nformat ascii 1.0\nobj_info num_cols 2\nobj_info num_rows 2\nelement vertex 4\n"
      "property float x\nproperty float y\nproperty float z\nend_header\n";
  const PointCloud c = Decode(head + "0 0 1\nnan nan nan\n1 0 1\n1 1 1\n");
  EXPECT_EQ(c.width, 2);
  EXPECT_EQ(c.height, 2);
  EXPECT_TRUE(std::isnan(c.points(1, 1)));
  const std::string three =
      "ply\nformat ascii 1.0\nobj_info num_cols 2\nobj_info num_rows 2\nelement vertex 3\n"
      "property float x\nproperty float y\nproperty float z\nend_header\n0 0 1\n1 0 1\n1 1 1\n";
  EXPECT_EQ(
      ErrorOf(three),
      "c.ply: obj_info num_cols 2 x num_rows 2 is not the 3 vertices (and there is no range_grid)");
}

const char* const kXyz = "element vertex 2\nproperty float x\nproperty float y\nproperty float z\n";

TEST(PlyFormatTest, HeaderErrorsNameTheLine) {
  EXPECT_EQ(ErrorOf("solid cube\n"), "c.ply: not a PLY file (the first line is not 'ply')");
  EXPECT_EQ(ErrorOf(""), "c.ply: not a PLY file (the first line is not 'ply')");
  EXPECT_EQ(
      ErrorOf("ply\nformat binary 1.0\n"),
      "c.ply: line 2: format 'binary' is not ascii, binary_little_endian or binary_big_endian");
  EXPECT_EQ(ErrorOf("ply\nformat ascii 2.0\n"), "c.ply: line 2: format version '2.0' is not 1.0");
  EXPECT_EQ(ErrorOf("ply\nformat ascii 1.0\nproperty float x\n"),
            "c.ply: line 3: property before any element");
  EXPECT_EQ(ErrorOf("ply\nformat ascii 1.0\nelement vertex 1\nproperty real x\n"),
            "c.ply: line 4: unknown property type 'real'");
  EXPECT_EQ(
      ErrorOf("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float x\n"),
      "c.ply: line 5: element 'vertex' has two properties 'x'");
  EXPECT_EQ(ErrorOf("ply\nformat ascii 1.0\nelement vertex many\n"),
            "c.ply: line 3: element 'vertex' count 'many' is not a count");
  EXPECT_EQ(
      ErrorOf("ply\nformat ascii 1.0\nelement face 1\nproperty list float int vertex_indices\n"),
      "c.ply: line 4: list 'vertex_indices' has a floating-point length type");
  EXPECT_EQ(ErrorOf("ply\nformat ascii 1.0\nvertex 3\n"),
            "c.ply: line 3: unknown header line 'vertex 3'");
  EXPECT_EQ(ErrorOf(std::string("ply\nformat ascii 1.0\n") + kXyz),
            "c.ply: no end_header line: not a PLY file, or its "
            "header is cut short");
  EXPECT_EQ(ErrorOf(std::string("ply\n") + kXyz + "end_header\n"),
            "c.ply: no format line in the header");
  EXPECT_EQ(ErrorOf("ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int "
                    "v\nend_header\n3 0 1 2\n"),
            "c.ply: no vertex element in the header");
  EXPECT_EQ(ErrorOf("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float "
                    "y\nend_header\n1 2\n"),
            "c.ply: no 'z' property in the vertex element");
  EXPECT_EQ(
      ErrorOf("ply\nformat ascii 1.0\nelement vertex 1\nproperty int x\nproperty float y\nproperty "
              "float z\n"
              "end_header\n1 2 3\n"),
      "c.ply: vertex property 'x' is an integer; x, y, z and the normals must be float or double");
  EXPECT_EQ(ErrorOf(std::string("ply\nformat ascii 1.0\n") + kXyz +
                    "element blank 3\nend_header\n1 2 3\n1 2 3\n"),
            "c.ply: line 7: element 'blank' has no properties");
}

TEST(PlyFormatTest, AsciiDataErrorsNameTheLine) {
  const std::string head = std::string("ply\nformat ascii 1.0\n") + kXyz +
                           "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  EXPECT_EQ(ErrorOf(head + "1 2 3\n4 5\n3 0 1 1\n"),
            "c.ply: line 11: element 'vertex' 1 of 2 has 2 values, too few");
  EXPECT_EQ(ErrorOf(head + "1 2 3\n4 5 6 7\n3 0 1 1\n"),
            "c.ply: line 11: element 'vertex' 1 of 2 has 4 values, its properties take 3");
  EXPECT_EQ(ErrorOf(head + "1 2 3\n4 x 6\n3 0 1 1\n"),
            "c.ply: line 11: property 'y': 'x' is not a number");
  EXPECT_EQ(ErrorOf(head + "1 2 3\n4 5 6\n9 0 1 1\n"),
            "c.ply: line 12: element 'face' 0 of 1: list 'vertex_indices' of 9 items, the line has "
            "3 more values");
  EXPECT_EQ(
      ErrorOf(head + "1 2 3\n4 5 6\n-3 0 1 1\n"),
      "c.ply: line 12: element 'face' 0 of 1: list 'vertex_indices' length '-3' is not a count");
  EXPECT_EQ(ErrorOf(head + "1 2 3\n4 5 6\n\n\n\n"),
            "c.ply: the data ends before element 'face' 0 of 1 (the file is cut short)");
  EXPECT_EQ(ErrorOf(head + "1 2 3\n4 5 6\n3 0 1 1\n7 8 9\n"),
            "c.ply: line 13: data after the last element (wrong element counts?)");
}

TEST(PlyFormatTest, BinaryListErrors) {
  const std::string head =
      "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\n"
      "property float y\nproperty float z\nelement face 1\nproperty list char int vertex_indices\n"
      "end_header\n";
  const std::string vertex = Raw<float>(true, {1, 2, 3});
  EXPECT_EQ(ErrorOf(head + vertex + Raw<int8_t>(true, {-1})),
            "c.ply: element 'face' 0 of 1: list 'vertex_indices' has a negative length");
  EXPECT_EQ(ErrorOf(head + vertex + Raw<int8_t>(true, {100}) + Raw<int32_t>(true, {1, 2})),
            "c.ply: the binary data ends inside element 'face' 0 of 1 (the file is cut short)");
  EXPECT_EQ(ErrorOf(head + vertex + Raw<int8_t>(true, {0}) + "trailing bytes are ignored"), "");
}

TEST(PlyFormatTest, RangeGridErrors) {
  const std::string head =
      "ply\nformat ascii 1.0\nobj_info num_cols 2\nobj_info num_rows 2\n" + std::string(kXyz) +
      "element range_grid 4\nproperty list uchar int vertex_indices\nend_header\n1 2 3\n4 5 6\n";
  EXPECT_EQ(ErrorOf(head + "1 0\n0\n1 5\n1 1\n"),
            "c.ply: range_grid entry 2 refers to vertex 5 of 2");
  EXPECT_EQ(ErrorOf(head + "1 0\n0\n1 -1\n1 1\n"),
            "c.ply: line 16: element 'range_grid' 2 of 4: '-1' is not a vertex index");
  const PointCloud c = Decode(head + "1 0\n0\n0\n1 1\n");
  EXPECT_EQ(c.width, 2);
  EXPECT_EQ(c.height, 2);
  EXPECT_EQ(c.points.col(3), Eigen::Vector3f(4, 5, 6));
  EXPECT_TRUE(std::isnan(c.points(0, 2)));
  EXPECT_EQ(ErrorOf("ply\nformat ascii 1.0\nobj_info num_cols 3\nobj_info num_rows 2\n" +
                    std::string(kXyz) +
                    "element range_grid 4\nproperty list uchar int vertex_indices\nend_header\n"),
            "c.ply: obj_info num_cols 3 x num_rows 2 is not the 4 range_grid entries");
  EXPECT_EQ(ErrorOf(std::string("ply\nformat ascii 1.0\n") + kXyz +
                    "element range_grid 4\nproperty int v\nend_header\n"),
            "c.ply: line 7: element range_grid must hold one list of integer vertex indices");
}

TEST(PlyFormatTest, HugeDeclaredSizesFailBeforeAllocating) {
  const std::string filler(1000, ' ');
  EXPECT_EQ(
      ErrorOf(
          "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000000\nproperty float x\n"
          "property float y\nproperty float z\nend_header\n" +
          filler),
      "c.ply: line 3: element vertex 1000000000000 is more than a cloud holds (2147483647)");
  EXPECT_EQ(
      ErrorOf("ply\nformat binary_little_endian 1.0\nelement vertex 2000000000\nproperty float x\n"
              "property float y\nproperty float z\nelement face 5\nproperty list uchar int "
              "v\nend_header\n" +
              filler),
      "c.ply: the elements (vertex 2000000000, face 5) need at least 24000000005 bytes, the file "
      "holds 1000 after "
      "the header: it is cut short or a count is wrong");
  EXPECT_EQ(ErrorOf("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float "
                    "y\nproperty float z\n"
                    "element face 18446744073709551615\nproperty list uchar int v\nend_header\n" +
                    filler),
            "c.ply: the elements (vertex 3, face 18446744073709551615) need more than 2^64 bytes, "
            "the file holds 1000 "
            "after the header: it is cut short or a count is wrong");
}

TEST(PlyFormatTest, EmptyCloudsAreErrors) {
  EXPECT_EQ(ErrorOf("ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float "
                    "y\nproperty float z\n"
                    "end_header\n"),
            "c.ply: element vertex 0: the point cloud holds no points");
}

}  // namespace
}  // namespace kg
