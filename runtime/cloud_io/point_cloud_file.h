#pragma once
// Point cloud files: PCD and PLY, read and written by the project's own
// parsers (pcd_format.h, ply_format.h; no PCL, so no VTK). The format follows
// the file extension (.pcd or .ply, any case). Files hold x y z, plus
// normal_x normal_y normal_z when the cloud has normals; organised clouds
// keep width x height (PCD always; PLY through PCL's obj_info num_cols /
// num_rows and range grid). Missing returns are NaN, as in kg::PointCloud (an
// organised PLY file stores only the valid points; the missing ones and
// their normals come back NaN). ASCII files hold the shortest decimal that
// reads back as the same float: no encoding loses precision.
// Reading validates the header against the file's size before allocating:
// untrusted files give kg::InputError, never a crash or an unbounded
// allocation.

#include <filesystem>
#include <optional>
#include <string_view>

#include "runtime/geometry/point_cloud.h"
#include "runtime/geometry/pose.h"

namespace kg {

// Length unit of the coordinates in a file (kg::PointCloud is always metres).
enum class LengthUnit { kMetres, kMillimetres };

// "m" or "mm".
std::optional<LengthUnit> ParseLengthUnit(std::string_view text);

struct CloudWriteOptions {
  LengthUnit unit = LengthUnit::kMetres;  // coordinates written in this unit
  bool binary = true;                     // false: ASCII PCD / PLY
  // With `binary`, a PCD file's data is LZF-compressed (DATA
  // binary_compressed, as PCL's savePCDFileBinaryCompressed). PLY has no
  // compressed form: true with a .ply path or with !binary is an
  // ArgumentError.
  bool compressed = false;
  // Pose of the points' frame S (e.g. the camera's optical frame) in the
  // world, stored as the PCD VIEWPOINT (translation in `unit`, float
  // precision); PLY files do not store it.
  Pose X_WS = Pose::Identity();
};

// Writes `cloud` (metres) atomically: a temporary file next to `path`, then a
// rename. Throws kg::InputError naming the file for an unknown extension, an
// empty cloud or a failed write (the target is then left untouched), and
// kg::ArgumentError for `compressed` without a binary PCD.
void WritePointCloud(const std::filesystem::path& path, const PointCloud& cloud,
                     const CloudWriteOptions& options = {});

// Reads a cloud and converts it to metres. Throws kg::InputError naming the
// file (and the line or field where one applies) when it is missing,
// unreadable or malformed, has an unknown extension, lacks an x, y or z
// field, holds no points or has infinite coordinates.
// When X_WS is non-null it receives the PCD VIEWPOINT (identity for PLY).
PointCloud ReadPointCloud(const std::filesystem::path& path, LengthUnit unit = LengthUnit::kMetres,
                          Pose* X_WS = nullptr);

}  // namespace kg
