#include "runtime/cloud_io/point_cloud_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <random>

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

struct Case {
  const char* ext;
  bool binary;
  bool normals;
};

class RoundTripTest : public ::testing::TestWithParam<Case> {};

TEST_P(RoundTripTest, KeepsPointsNormalsAndOrganisation) {
  const Case c = GetParam();
  const auto dir = testing::FreshTempDir("cloud_io");
  const PointCloud cloud = Organised(c.normals);
  const auto path = dir / (std::string("cloud") + c.ext);
  CloudWriteOptions options;
  options.binary = c.binary;
  WritePointCloud(path, cloud, options);
  const PointCloud back = ReadPointCloud(path);
  ExpectSame(cloud, back, c.binary ? 0.0f : 1e-5f);
  EXPECT_EQ(back.width, 4);
  EXPECT_EQ(back.height, 3);
  // Only the target file remains (the temporary was renamed).
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1);
}

INSTANTIATE_TEST_SUITE_P(Formats, RoundTripTest,
                         ::testing::Values(Case{".pcd", true, false}, Case{".pcd", false, true},
                                           Case{".ply", true, true}, Case{".PLY", false, false}));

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
