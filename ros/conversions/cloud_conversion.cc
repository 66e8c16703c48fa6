#include "ros/conversions/cloud_conversion.h"

#include <cstring>
#include <limits>

#include "runtime/common/error.h"

namespace kg::ros_bridge {
namespace {

constexpr int kPointStep = 16;  // x, y, z float32 and 4 bytes of padding

sensor_msgs::PointField Field(const char* name, int offset) {
  sensor_msgs::PointField f;
  f.name = name;
  f.offset = offset;
  f.datatype = sensor_msgs::PointField::FLOAT32;
  f.count = 1;
  return f;
}

}  // namespace

void ToRosCloud(const PointCloud& cloud, const std::string& frame_id,
                sensor_msgs::PointCloud2& out) {
  KG_CHECK_ARG(static_cast<Eigen::Index>(cloud.width) * cloud.height == cloud.size(),
               "cloud: width x height (", cloud.width, " x ", cloud.height, ") is not its size ",
               cloud.size());
  out.header.frame_id = frame_id;
  out.height = cloud.height;
  out.width = cloud.width;
  out.fields = {Field("x", 0), Field("y", 4), Field("z", 8)};
  out.is_bigendian = false;
  out.point_step = kPointStep;
  out.row_step = kPointStep * cloud.width;
  out.data.resize(static_cast<std::size_t>(kPointStep) * cloud.size());
  bool dense = true;
  for (Eigen::Index i = 0; i < cloud.size(); ++i) {
    unsigned char* p = out.data.data() + kPointStep * i;
    std::memcpy(p, cloud.points.col(i).data(), 3 * sizeof(float));
    std::memset(p + 12, 0, 4);
    dense = dense && cloud.valid(i);
  }
  out.is_dense = dense;
}

void FromRosCloud(const sensor_msgs::PointCloud2& msg, const std::string& source,
                  PointCloud& cloud) {
  const auto fail = [&](const std::string& why) { throw InputError(source + ": " + why); };
  if (msg.is_bigendian) fail("big-endian point clouds are not supported");
  struct Axis {
    const char* name;
    int offset = -1;
    int size = 0;  // 4 (float32) or 8 (float64)
  } axes[3] = {{"x"}, {"y"}, {"z"}};
  for (const sensor_msgs::PointField& f : msg.fields) {
    for (Axis& a : axes) {
      if (f.name != a.name) continue;
      if (f.datatype == sensor_msgs::PointField::FLOAT32) {
        a.size = 4;
      } else if (f.datatype == sensor_msgs::PointField::FLOAT64) {
        a.size = 8;
      } else {
        fail(std::string("field ") + a.name + " is of datatype " + std::to_string(f.datatype) +
             ", expected float32 (7) or float64 (8)");
      }
      a.offset = static_cast<int>(f.offset);
    }
  }
  for (const Axis& a : axes) {
    if (a.offset < 0) fail(std::string("no field ") + a.name);
    if (static_cast<std::size_t>(a.offset) + a.size > msg.point_step)
      fail(std::string("field ") + a.name + " ends beyond the point step " +
           std::to_string(msg.point_step));
  }
  const std::size_t width = msg.width, height = msg.height;
  if (width > 0 && height > 0 && msg.row_step < width * msg.point_step)
    fail("row step " + std::to_string(msg.row_step) + " is less than width x point step");
  if (msg.data.size() < height * msg.row_step)
    fail("data holds " + std::to_string(msg.data.size()) + " bytes, height x row step is " +
         std::to_string(height * msg.row_step));
  const Eigen::Index n = static_cast<Eigen::Index>(width * height);
  cloud.points.resize(3, n);
  cloud.normals.resize(3, 0);
  cloud.width = static_cast<int>(height > 1 ? width : n);
  cloud.height = height > 1 ? static_cast<int>(height) : 1;
  for (std::size_t r = 0; r < height; ++r) {
    const unsigned char* row = msg.data.data() + r * msg.row_step;
    for (std::size_t c = 0; c < width; ++c) {
      const unsigned char* p = row + c * msg.point_step;
      const Eigen::Index i = static_cast<Eigen::Index>(r * width + c);
      for (int k = 0; k < 3; ++k) {
        if (axes[k].size == 4) {
          float v;
          std::memcpy(&v, p + axes[k].offset, 4);
          cloud.points(k, i) = v;
        } else {
          double v;
          std::memcpy(&v, p + axes[k].offset, 8);
          cloud.points(k, i) = static_cast<float>(v);
        }
      }
    }
  }
}

}  // namespace kg::ros_bridge
