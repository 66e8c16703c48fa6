#include "runtime/cloud_io/point_cloud_file.h"

#include <cctype>
#include <cmath>
#include <string>

#include "runtime/cloud_io/pcd_format.h"
#include "runtime/cloud_io/ply_format.h"
#include "runtime/common/atomic_file.h"
#include "runtime/common/error.h"
#include "runtime/common/file_bytes.h"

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

}  // namespace

std::optional<LengthUnit> ParseLengthUnit(std::string_view text) {
  if (text == "m") return LengthUnit::kMetres;
  if (text == "mm") return LengthUnit::kMillimetres;
  return std::nullopt;
}

void WritePointCloud(const std::filesystem::path& path, const PointCloud& cloud,
                     const CloudWriteOptions& options) {
  const Format format = FormatOf(path);
  KG_CHECK_ARG(!options.compressed || (options.binary && format == Format::kPcd),
               "options.compressed needs options.binary and a .pcd file, not ", path.string());
  if (cloud.empty()) throw InputError(path.string() + ": refusing to write an empty point cloud");
  if (cloud.organised() && static_cast<Eigen::Index>(cloud.width) * cloud.height != cloud.size()) {
    throw InputError(path.string() + ": organised cloud of " + std::to_string(cloud.size()) +
                     " points is not " + std::to_string(cloud.width) + " x " +
                     std::to_string(cloud.height));
  }
  const float scale = Scale(options.unit);
  std::string bytes;
  if (format == Format::kPcd) {
    PcdViewpoint viewpoint;
    viewpoint.origin = options.X_WS.translation().cast<float>() * scale;
    viewpoint.orientation = Eigen::Quaternionf(options.X_WS.linear().cast<float>()).normalized();
    const PcdEncoding encoding = !options.binary      ? PcdEncoding::kAscii
                                 : options.compressed ? PcdEncoding::kBinaryCompressed
                                                      : PcdEncoding::kBinary;
    bytes = EncodePcd(cloud, scale, encoding, viewpoint, path.string());
  } else {
    bytes = EncodePly(cloud, scale,
                      options.binary ? PlyEncoding::kBinaryLittleEndian : PlyEncoding::kAscii);
  }
  WriteFileAtomically(path, bytes);
}

PointCloud ReadPointCloud(const std::filesystem::path& path, LengthUnit unit, Pose* X_WS) {
  const Format format = FormatOf(path);
  if (!std::filesystem::is_regular_file(path)) {
    throw InputError(path.string() + ": no such point cloud file");
  }
  const std::string bytes = ReadFileBytes(path, "the point cloud file");
  PcdViewpoint viewpoint;
  PointCloud out = format == Format::kPcd ? DecodePcd(bytes, path.string(), &viewpoint)
                                          : DecodePly(bytes, path.string());
  const float inv = 1.0f / Scale(unit);
  for (Eigen::Index i = 0; i < out.size(); ++i) {
    auto p = out.points.col(i);
    if (std::isinf(p.x()) || std::isinf(p.y()) || std::isinf(p.z())) {
      throw InputError(path.string() + ": point " + std::to_string(i) +
                       " has an infinite coordinate");
    }
    p *= inv;
  }
  if (X_WS != nullptr) {
    const Eigen::Quaternionf& q = viewpoint.orientation;
    if (!viewpoint.origin.allFinite() || !q.coeffs().allFinite() || q.norm() < 1e-6f) {
      throw InputError(path.string() + ": VIEWPOINT is not a valid pose");
    }
    *X_WS = MakePose(q.normalized().toRotationMatrix().cast<double>(),
                     (viewpoint.origin * inv).cast<double>());
  }
  return out;
}

}  // namespace kg
