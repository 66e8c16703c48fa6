// kg::ReadPointCloud against PCL's own readers (pcl::PCDReader,
// pcl::PLYReader), point for point: on the real clouds and meshes in
// ../shared/data/real, on clouds PCL writes in each encoding, and on the
// files kg::WritePointCloud writes (which PCL must read as well). Also the
// LZF codec against PCL's.

#include <gtest/gtest.h>
#include <pcl/PCLPointCloud2.h>
#include <pcl/common/io.h>
#include <pcl/console/print.h>
#include <pcl/conversions.h>
#include <pcl/io/lzf.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "runtime/cloud_io/lzf.h"
#include "runtime/cloud_io/point_cloud_file.h"
#include "tests/testing/test_paths.h"

namespace kg {
namespace {

namespace fs = std::filesystem;

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// The same float bit for bit, or both NaN.
bool Same(float a, float b) {
  return (std::isnan(a) && std::isnan(b)) || std::memcmp(&a, &b, sizeof(float)) == 0;
}

class PclAgreementTest : public ::testing::Test {
 protected:
  // PCL warns about fields a point type lacks (curvature, ...): not failures here.
  void SetUp() override { pcl::console::setVerbosityLevel(pcl::console::L_ERROR); }

  // Reads `path` with PCL and with kg::ReadPointCloud and expects the same
  // points, normals, layout and (PCD) viewpoint.
  static void ExpectAgreement(const fs::path& path) {
    SCOPED_TRACE(path.string());
    pcl::PCLPointCloud2 blob;
    Eigen::Vector4f origin;
    Eigen::Quaternionf orientation;
    int version = 0;
    const bool pcd = path.extension() == ".pcd";
    const int status =
        pcd ? pcl::PCDReader().read(path.string(), blob, origin, orientation, version)
            : pcl::PLYReader().read(path.string(), blob, origin, orientation, version);
    ASSERT_EQ(status, 0) << "PCL cannot read it";
    Pose X_WS = Pose::Identity();
    const PointCloud ours = ReadPointCloud(path, LengthUnit::kMetres, &X_WS);
    ASSERT_EQ(ours.size(), static_cast<Eigen::Index>(blob.width) * blob.height);
    EXPECT_EQ(ours.width, static_cast<int>(blob.width));
    EXPECT_EQ(ours.height, static_cast<int>(blob.height));

    pcl::PointCloud<pcl::PointXYZ> xyz;
    pcl::fromPCLPointCloud2(blob, xyz);
    int differ = 0;
    for (Eigen::Index i = 0; i < ours.size(); ++i) {
      const pcl::PointXYZ& p = xyz[static_cast<size_t>(i)];
      const bool same = Same(p.x, ours.points(0, i)) && Same(p.y, ours.points(1, i)) &&
                        Same(p.z, ours.points(2, i));
      if (!same && ++differ <= 5) {
        ADD_FAILURE() << "point " << i << ": PCL " << p.x << " " << p.y << " " << p.z << ", ours "
                      << ours.points.col(i).transpose();
      }
    }
    EXPECT_EQ(differ, 0);

    const bool normals = pcl::getFieldIndex(blob, "normal_x") >= 0 &&
                         pcl::getFieldIndex(blob, "normal_y") >= 0 &&
                         pcl::getFieldIndex(blob, "normal_z") >= 0;
    ASSERT_EQ(ours.has_normals(), normals);
    if (normals) {
      pcl::PointCloud<pcl::Normal> n;
      pcl::fromPCLPointCloud2(blob, n);
      differ = 0;
      for (Eigen::Index i = 0; i < ours.size(); ++i) {
        const pcl::Normal& q = n[static_cast<size_t>(i)];
        differ += Same(q.normal_x, ours.normals(0, i)) && Same(q.normal_y, ours.normals(1, i)) &&
                          Same(q.normal_z, ours.normals(2, i))
                      ? 0
                      : 1;
      }
      EXPECT_EQ(differ, 0);
    }
    if (pcd) {
      EXPECT_EQ((X_WS.translation() - origin.head<3>().cast<double>()).norm(), 0.0);
      EXPECT_TRUE(
          X_WS.linear().isApprox(orientation.normalized().toRotationMatrix().cast<double>(), 1e-6));
    }
  }
};

// The real data, or a skip saying why it is absent.
std::vector<fs::path> RealFiles(const char* folder, const char* ext) {
  std::vector<fs::path> files;
  const fs::path dir = testing::SharedDir() / "data" / "real" / folder;
  if (!fs::is_directory(dir)) return files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ext) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST_F(PclAgreementTest, RealClouds) {
  const std::vector<fs::path> files = RealFiles("clouds", ".pcd");
  if (files.empty())
    GTEST_SKIP() << "no real clouds in " << (testing::SharedDir() / "data/real/clouds").string();
  for (const fs::path& f : files) ExpectAgreement(f);
}

TEST_F(PclAgreementTest, RealMeshesAsPlyClouds) {
  const std::vector<fs::path> files = RealFiles("meshes", ".ply");
  if (files.empty())
    GTEST_SKIP() << "no real meshes in " << (testing::SharedDir() / "data/real/meshes").string();
  for (const fs::path& f : files) ExpectAgreement(f);
}

// A PCL cloud with padding, colour, normals and curvature; organised clouds
// have missing returns.
pcl::PointCloud<pcl::PointXYZRGBNormal> PclCloud(bool organised) {
  pcl::PointCloud<pcl::PointXYZRGBNormal> cloud;
  cloud.width = organised ? 8 : 48;
  cloud.height = organised ? 6 : 1;
  cloud.resize(48);
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-2, 2);
  for (size_t i = 0; i < cloud.size(); ++i) {
    auto& p = cloud[i];
    p.x = u(rng);
    p.y = u(rng);
    p.z = 1e-3f * u(rng);
    p.r = static_cast<uint8_t>(i);
    p.g = 200;
    p.b = 7;
    p.normal_x = u(rng);
    p.normal_y = u(rng);
    p.normal_z = 1;
    p.curvature = 0.5f;
    if (organised && i % 7 == 3) p.x = p.y = p.z = kNaN;
  }
  cloud.is_dense = !organised;
  cloud.sensor_origin_ = Eigen::Vector4f(0.1f, -0.2f, 1.5f, 0);
  cloud.sensor_orientation_ =
      Eigen::Quaternionf(Eigen::AngleAxisf(0.7f, Eigen::Vector3f(1, 2, 3).normalized()));
  return cloud;
}

TEST_F(PclAgreementTest, CloudsPclWritesInEveryEncoding) {
  const fs::path dir = testing::FreshTempDir("pcl_written");
  for (bool organised : {false, true}) {
    const auto cloud = PclCloud(organised);
    const std::string tag = organised ? "organised" : "flat";
    pcl::PCDWriter pcd;
    ASSERT_EQ(pcd.writeASCII((dir / (tag + "_ascii.pcd")).string(), cloud), 0);
    ASSERT_EQ(pcd.writeBinary((dir / (tag + "_binary.pcd")).string(), cloud), 0);
    ASSERT_EQ(pcd.writeBinaryCompressed((dir / (tag + "_compressed.pcd")).string(), cloud), 0);
    pcl::PointCloud<pcl::PointXYZ> xyz;
    pcl::copyPointCloud(cloud, xyz);
    ASSERT_EQ(pcd.writeBinaryCompressed((dir / (tag + "_xyz_compressed.pcd")).string(), xyz), 0);
    pcl::PLYWriter ply;
    ASSERT_EQ(ply.write((dir / (tag + "_binary_camera.ply")).string(), cloud, true, true), 0);
    ASSERT_EQ(ply.write((dir / (tag + "_binary_grid.ply")).string(), cloud, true, false), 0);
    ASSERT_EQ(ply.write((dir / (tag + "_ascii_grid.ply")).string(), cloud, false, false), 0);
    // PCL's ASCII PLY writer prints missing returns as "nan", which its own
    // reader rejects: only the dense cloud with a camera.
    if (!organised) {
      ASSERT_EQ(ply.write((dir / (tag + "_ascii_camera.ply")).string(), cloud, false, true), 0);
    }
  }
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    ExpectAgreement(entry.path());
    ++files;
  }
  EXPECT_EQ(files, 15);
}

TEST_F(PclAgreementTest, PclReadsWhatWeWrite) {
  const fs::path dir = testing::FreshTempDir("kg_written");
  PointCloud cloud;
  cloud.width = 6;
  cloud.height = 4;
  cloud.points.resize(3, 24);
  cloud.normals.resize(3, 24);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1, 1);
  for (int i = 0; i < 24; ++i) {
    cloud.points.col(i) << u(rng), u(rng), 0.5f + u(rng);
    cloud.normals.col(i) = Eigen::Vector3f(u(rng), u(rng), 1).normalized();
  }
  cloud.points.col(5).setConstant(kNaN);
  cloud.points.col(17).setConstant(kNaN);
  PointCloud flat = cloud;
  flat.points.col(5).setConstant(0.25f);
  flat.points.col(17).setConstant(-0.25f);
  flat.width = 24;
  flat.height = 1;
  for (const PointCloud* c : {&cloud, &flat}) {
    const std::string tag = c->organised() ? "organised" : "flat";
    for (bool binary : {false, true}) {
      for (bool compressed : {false, true}) {
        if (compressed && !binary) continue;
        CloudWriteOptions options;
        options.binary = binary;
        options.compressed = compressed;
        options.X_WS =
            MakePose(AxisAngle(Eigen::Vector3d(0, 1, 1), 0.3), Eigen::Vector3d(0.5, 0, -1));
        const std::string name = tag + (compressed ? "_compressed" : binary ? "_binary" : "_ascii");
        WritePointCloud(dir / (name + ".pcd"), *c, options);
        if (!compressed) WritePointCloud(dir / (name + ".ply"), *c, options);
      }
    }
  }
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    ExpectAgreement(entry.path());
    ++files;
  }
  EXPECT_EQ(files, 10);
}

TEST_F(PclAgreementTest, LzfStreamsAreInterchangeable) {
  std::mt19937 rng(5);
  std::string data;
  for (int i = 0; i < 50000; ++i) {
    const float v = i % 11 == 0 ? kNaN : 0.01f * static_cast<float>(rng() % 300);
    data.append(reinterpret_cast<const char*>(&v), sizeof(v));
  }
  // Ours compressed, PCL's decompressor.
  const std::string ours = LzfCompress(data);
  std::string back(data.size(), '\0');
  ASSERT_EQ(pcl::lzfDecompress(ours.data(), static_cast<unsigned>(ours.size()), back.data(),
                               static_cast<unsigned>(back.size())),
            data.size());
  EXPECT_EQ(back, data);
  // PCL's compressed, our decompressor.
  std::string theirs(data.size() * 2, '\0');
  const unsigned size = pcl::lzfCompress(data.data(), static_cast<unsigned>(data.size()),
                                         theirs.data(), static_cast<unsigned>(theirs.size()));
  ASSERT_GT(size, 0u);
  theirs.resize(size);
  std::string error;
  std::fill(back.begin(), back.end(), '\0');
  ASSERT_TRUE(LzfDecompress(theirs, back.data(), back.size(), &error)) << error;
  EXPECT_EQ(back, data);
}

}  // namespace
}  // namespace kg
