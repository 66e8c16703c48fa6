#pragma once
// The cloud `kgrasp detect` perceives, from a file: a PCD or PLY point cloud,
// or a 16-bit depth PNG with its pinhole intrinsics (runtime/cloud_io/
// depth_image.h), back-projected into an organised camera-frame cloud.

#include <filesystem>
#include <string>

#include "runtime/geometry/point_cloud.h"

namespace kg {

struct SensorSource {
  std::filesystem::path cloud;       // .pcd or .ply; or empty, and then:
  std::filesystem::path depth;       // 16-bit depth PNG
  std::filesystem::path intrinsics;  // JSON: fx, fy, cx, cy, width, height, depth_scale
  // The file errors name: the cloud, or the depth image.
  std::string name() const { return cloud.empty() ? depth.string() : cloud.string(); }
};

// Reads the source's cloud (coordinates as stored: SegmentCloud settles the
// units). Throws kg::ArgumentError for a source with both or neither of
// cloud and depth, or depth without intrinsics; kg::InputError naming the
// file for anything the readers reject and for a cloud without a single
// valid point (every point NaN, or a depth image of zeros).
PointCloud ReadSensorCloud(const SensorSource& source);

}  // namespace kg
