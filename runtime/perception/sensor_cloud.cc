#include "runtime/perception/sensor_cloud.h"

#include "runtime/cloud_io/depth_image.h"
#include "runtime/cloud_io/point_cloud_file.h"
#include "runtime/common/error.h"

namespace kg {

PointCloud ReadSensorCloud(const SensorSource& source) {
  KG_CHECK_ARG(source.cloud.empty() != source.depth.empty(),
               "give either a cloud file or a depth image, not both or neither");
  KG_CHECK_ARG(source.depth.empty() || !source.intrinsics.empty(),
               "a depth image needs its intrinsics file");
  PointCloud cloud;
  if (!source.cloud.empty()) {
    cloud = ReadPointCloud(source.cloud, LengthUnit::kMetres);
  } else {
    const DepthIntrinsics k = ReadDepthIntrinsics(source.intrinsics);
    cloud = DepthImageToCloud(ReadDepthPng(source.depth), k, source.depth.string());
  }
  if (CountValid(cloud) == 0) {
    throw InputError(source.name() + ": no valid point in " + std::to_string(cloud.size()) +
                     (source.cloud.empty() ? " pixels (every depth sample is 0)"
                                           : " points (every point is NaN)"));
  }
  return cloud;
}

}  // namespace kg
