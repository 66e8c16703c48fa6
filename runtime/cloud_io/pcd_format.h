#pragma once
// The PCD format (PCL's Point Cloud Data file), read and written without
// PCL. Internal to runtime/cloud_io: point_cloud_file.h is the API.
//
// Reads header versions 0.5 to 0.7 (VERSION optional, COLUMNS for FIELDS,
// COUNT optional), FIELDS / SIZE / TYPE / COUNT, WIDTH / HEIGHT (the layout
// of organised clouds), VIEWPOINT, POINTS and DATA ascii, binary (points one
// after another, little-endian) or binary_compressed (two little-endian
// uint32 sizes, compressed then raw, and LZF data holding each field's
// values for all points in turn, padding fields '_' left out, as PCL writes
// it). Fields x, y, z (and normal_x, normal_y, normal_z when all three are
// there) must be F 4 or F 8 with COUNT 1; every other field is skipped by its
// SIZE x COUNT bytes (or COUNT ASCII values). Bytes after the binary data
// are ignored (PCL's own writer leaves some); ASCII lines beyond POINTS are
// an error.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <string_view>

#include "runtime/geometry/point_cloud.h"

namespace kg {

// The PCD VIEWPOINT: the sensor's pose in the cloud's frame.
struct PcdViewpoint {
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();                 // file units
  Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();  // as stored
};

enum class PcdEncoding { kAscii, kBinary, kBinaryCompressed };

// Decodes a whole PCD file: points in the file's units, normals when the
// file has them, width x height as stored. Throws kg::InputError starting
// with "<name>: " (and the line number where one applies) for any malformed
// or unsupported input, an empty cloud or a header that claims more data
// than the file holds (checked before anything is allocated).
PointCloud DecodePcd(std::string_view bytes, const std::string& name, PcdViewpoint* viewpoint);

// Encodes `cloud` (points times `scale`, normals as they are) as fields x y z
// [normal_x normal_y normal_z] of F 4. Throws kg::InputError naming `name`
// when binary_compressed data would not fit its 32-bit sizes.
std::string EncodePcd(const PointCloud& cloud, float scale, PcdEncoding encoding,
                      const PcdViewpoint& viewpoint, const std::string& name);

}  // namespace kg
