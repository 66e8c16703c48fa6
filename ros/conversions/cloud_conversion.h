#pragma once
// sensor_msgs/PointCloud2 <-> kg::PointCloud, without PCL: the fields x, y
// and z (float32 or float64, any offsets and point step, little-endian),
// organised (height > 1, row-major, NaN where there is no return) or not.

#include <sensor_msgs/PointCloud2.h>

#include <string>

#include "runtime/geometry/point_cloud.h"

namespace kg::ros_bridge {

// Writes `cloud` (metres, in frame `frame_id`) as x, y, z float32 fields,
// 16 bytes a point (the padding PCL's PointXYZ has), dense only when every
// point is finite. Reuses `out`'s storage. Throws kg::ArgumentError for an
// organised cloud whose width x height is not its size.
void ToRosCloud(const PointCloud& cloud, const std::string& frame_id,
                sensor_msgs::PointCloud2& out);

// Reads x, y and z of `msg` into `cloud` (reusing its storage; normals
// cleared). `source` names the cloud in errors (the topic). Throws
// kg::InputError naming `source` for a missing x, y or z field, a field of
// another type than float32/float64, a big-endian cloud, a point step or row
// step too small for the fields, or data shorter than height x row_step.
void FromRosCloud(const sensor_msgs::PointCloud2& msg, const std::string& source,
                  PointCloud& cloud);

}  // namespace kg::ros_bridge
