#include "runtime/cloud_io/point_cloud_file.h"

#include <pcl/PCLPointCloud2.h>
#include <pcl/common/io.h>
#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>

#include "runtime/common/atomic_file.h"
#include "runtime/common/error.h"

namespace kg {
namespace {

enum class Format { kPcd, kPly };

Format FormatOf(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".pcd") return Format::kPcd;
  if (ext == ".ply") return Format::kPly;
  throw InputError(path.string() + ": unknown point cloud extension '" + ext +
                   "' (expected .pcd or .ply)");
}

float Scale(LengthUnit unit) { return unit == LengthUnit::kMillimetres ? 1000.0f : 1.0f; }

// Fills a PCL cloud of PointT from `cloud`, coordinates times `scale`, with
// the viewpoint X_WS.
template <typename PointT>
pcl::PointCloud<PointT> ToPcl(const PointCloud& cloud, float scale, const Pose& X_WS) {
  pcl::PointCloud<PointT> out;
  const Eigen::Vector3f origin = X_WS.translation().cast<float>() * scale;
  out.sensor_origin_ = Eigen::Vector4f(origin.x(), origin.y(), origin.z(), 0.0f);
  out.sensor_orientation_ = Eigen::Quaternionf(X_WS.linear().cast<float>()).normalized();
  out.resize(static_cast<size_t>(cloud.size()));
  out.width = static_cast<std::uint32_t>(cloud.organised() ? cloud.width : cloud.size());
  out.height = static_cast<std::uint32_t>(cloud.organised() ? cloud.height : 1);
  out.is_dense = CountValid(cloud) == cloud.size();
  for (Eigen::Index i = 0; i < cloud.size(); ++i) {
    PointT& p = out[static_cast<size_t>(i)];
    p.x = cloud.points(0, i) * scale;
    p.y = cloud.points(1, i) * scale;
    p.z = cloud.points(2, i) * scale;
    if constexpr (std::is_same_v<PointT, pcl::PointNormal>) {
      p.normal_x = cloud.normals(0, i);
      p.normal_y = cloud.normals(1, i);
      p.normal_z = cloud.normals(2, i);
    }
  }
  return out;
}

template <typename PointT>
int Save(const std::string& path, const pcl::PointCloud<PointT>& cloud, Format format,
         bool binary) {
  if (format == Format::kPcd) {
    return binary ? pcl::io::savePCDFileBinary(path, cloud)
                  : pcl::io::savePCDFileASCII(path, cloud);
  }
  // No camera element: PCL's reader warns about its own camera properties.
  pcl::PLYWriter writer;
  return writer.write(path, cloud, binary, /*use_camera=*/false);
}

}  // namespace

std::optional<LengthUnit> ParseLengthUnit(std::string_view text) {
  if (text == "m") return LengthUnit::kMetres;
  if (text == "mm") return LengthUnit::kMillimetres;
  return std::nullopt;
}

void WritePointCloud(const std::filesystem::path& path, const PointCloud& cloud,
                     const CloudWriteOptions& options) {
  const Format format = FormatOf(path);
  if (cloud.empty()) throw InputError(path.string() + ": refusing to write an empty point cloud");
  if (cloud.organised() && static_cast<Eigen::Index>(cloud.width) * cloud.height != cloud.size()) {
    throw InputError(path.string() + ": organised cloud of " + std::to_string(cloud.size()) +
                     " points is not " + std::to_string(cloud.width) + " x " +
                     std::to_string(cloud.height));
  }
  const float scale = Scale(options.unit);
  WriteAtomically(path, [&](const std::filesystem::path& tmp) {
    int status = -1;
    try {
      status = cloud.has_normals()
                   ? Save(tmp.string(), ToPcl<pcl::PointNormal>(cloud, scale, options.X_WS), format,
                          options.binary)
                   : Save(tmp.string(), ToPcl<pcl::PointXYZ>(cloud, scale, options.X_WS), format,
                          options.binary);
    } catch (const std::exception&) {
      status = -1;
    }
    if (status != 0) throw InputError(path.string() + ": cannot write the point cloud (is the folder writable?)");
  });
}

PointCloud ReadPointCloud(const std::filesystem::path& path, LengthUnit unit, Pose* X_WS) {
  const Format format = FormatOf(path);
  if (!std::filesystem::is_regular_file(path)) {
    throw InputError(path.string() + ": no such point cloud file");
  }
  pcl::PCLPointCloud2 blob;
  Eigen::Vector4f origin = Eigen::Vector4f::Zero();
  Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
  int status = -1;
  try {
    if (format == Format::kPcd) {
      // PCL 1.13's PCDReader::read crashes on a header without fields or
      // points (e.g. a text file): check the header first.
      pcl::PCDReader reader;
      int version = 0, data_type = 0;
      unsigned int data_start = 0;
      if (reader.readHeader(path.string(), blob, origin, orientation, version, data_type,
                            data_start) < 0 ||
          blob.fields.empty() || static_cast<size_t>(blob.width) * blob.height == 0) {
        throw InputError(path.string() + ": not a PCD file with fields and points (bad header)");
      }
      status = reader.read(path.string(), blob, origin, orientation, version);
    } else {
      status = pcl::io::loadPLYFile(path.string(), blob);
    }
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(path.string() + ": cannot parse the point cloud: " + e.what());
  }
  if (status < 0) throw InputError(path.string() + ": cannot parse the point cloud (malformed?)");
  for (const char* field : {"x", "y", "z"}) {
    if (pcl::getFieldIndex(blob, field) < 0) {
      throw InputError(path.string() + ": no '" + field + "' field in the point cloud");
    }
  }
  const bool normals = pcl::getFieldIndex(blob, "normal_x") >= 0 &&
                       pcl::getFieldIndex(blob, "normal_y") >= 0 &&
                       pcl::getFieldIndex(blob, "normal_z") >= 0;
  const size_t n = static_cast<size_t>(blob.width) * blob.height;
  if (n == 0) throw InputError(path.string() + ": the point cloud holds no points");

  PointCloud out;
  out.points.resize(3, static_cast<Eigen::Index>(n));
  out.width = static_cast<int>(blob.width);
  out.height = static_cast<int>(blob.height);
  const float inv = 1.0f / Scale(unit);
  if (X_WS != nullptr) {
    if (!origin.allFinite() || !orientation.coeffs().allFinite() || orientation.norm() < 1e-6f) {
      throw InputError(path.string() + ": VIEWPOINT is not a valid pose");
    }
    *X_WS = MakePose(orientation.normalized().toRotationMatrix().cast<double>(),
                     (origin.head<3>() * inv).cast<double>());
  }
  auto copy = [&](const auto& pcl_cloud) {
    if (pcl_cloud.size() != n) {
      throw InputError(path.string() + ": header says " + std::to_string(n) + " points, read " +
                       std::to_string(pcl_cloud.size()));
    }
    for (size_t i = 0; i < n; ++i) {
      const auto& p = pcl_cloud[i];
      out.points.col(static_cast<Eigen::Index>(i)) << p.x * inv, p.y * inv, p.z * inv;
      if (std::isinf(p.x) || std::isinf(p.y) || std::isinf(p.z)) {
        throw InputError(path.string() + ": point " + std::to_string(i) +
                         " has an infinite coordinate");
      }
    }
  };
  if (normals) {
    pcl::PointCloud<pcl::PointNormal> cloud;
    pcl::fromPCLPointCloud2(blob, cloud);
    copy(cloud);
    out.normals.resize(3, static_cast<Eigen::Index>(n));
    for (size_t i = 0; i < n; ++i) {
      out.normals.col(static_cast<Eigen::Index>(i)) << cloud[i].normal_x, cloud[i].normal_y,
          cloud[i].normal_z;
    }
  } else {
    pcl::PointCloud<pcl::PointXYZ> cloud;
    pcl::fromPCLPointCloud2(blob, cloud);
    copy(cloud);
  }
  return out;
}

}  // namespace kg
