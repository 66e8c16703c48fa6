#pragma once
// Depth images in, as datasets and ROS bags give them: a 16-bit grey PNG
// (one depth sample per pixel, 0 = no return) and pinhole intrinsics in a
// JSON file, back-projected into an organised cloud in the camera's optical
// frame (x right, y down, z forward), metres, NaN where there is no return.
//
//   {"fx": 570.3, "fy": 570.3, "cx": 319.5, "cy": 239.5,
//    "width": 640, "height": 480, "depth_scale": 0.001}
//
// depth_scale is metres per depth unit (0.001 for millimetres, the usual
// case and the default when the field is absent). The PNG is decoded with
// libpng.

#include <cstdint>
#include <filesystem>
#include <vector>

#include "runtime/geometry/point_cloud.h"

namespace kg {

struct DepthIntrinsics {
  double fx = 0, fy = 0, cx = 0, cy = 0;  // pixels
  int width = 0, height = 0;              // pixels
  double depth_scale = 0.001;             // metres per depth unit
};

struct DepthImage {
  int width = 0, height = 0;
  std::vector<std::uint16_t> depth;  // row-major, width x height, 0 = no return
};

// Reads pinhole intrinsics. Throws kg::InputError naming the file and the
// field for a missing or unreadable file, malformed JSON, a missing,
// non-numeric, non-positive or non-finite field, or an unknown field.
DepthIntrinsics ReadDepthIntrinsics(const std::filesystem::path& path);

// Reads a 16-bit single-channel PNG. Throws kg::InputError naming the file
// for a missing or unreadable file, a file that is not a PNG, a corrupt
// PNG, or one that is not 16-bit grey (an 8-bit or colour image is not a
// depth image).
DepthImage ReadDepthPng(const std::filesystem::path& path);

// Back-projects `image` with `k` into an organised cloud (metres, camera
// optical frame). Throws kg::InputError naming `image_name` when the image
// size is not the intrinsics' width x height.
PointCloud DepthImageToCloud(const DepthImage& image, const DepthIntrinsics& k,
                             const std::string& image_name);

// Writes `image` as a 16-bit grey PNG, atomically. Throws kg::InputError
// naming the file when it cannot be written, kg::ArgumentError for an image
// whose size does not match its samples.
void WriteDepthPng(const std::filesystem::path& path, const DepthImage& image);

}  // namespace kg
