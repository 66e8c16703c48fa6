#include "ros/conversions/detection_conversion.h"

#include <algorithm>

#include "ros/conversions/pose_conversion.h"
#include "runtime/common/error.h"

namespace kg::ros_bridge {

kgrasp_msgs::DetectionArray ToDetectionArray(const CloudDetection& detection,
                                             const PointCloud& cloud,
                                             const std_msgs::Header& header,
                                             int max_cluster_points) {
  KG_CHECK_ARG(max_cluster_points > 0, "max_cluster_points must be positive, got ",
               max_cluster_points);
  kgrasp_msgs::DetectionArray out;
  out.header = header;
  const TableTopResult& table = detection.table;
  out.table_found = table.status != TableTopStatus::kNoPlane;
  if (out.table_found) {
    out.table_plane = {table.normal.x(), table.normal.y(), table.normal.z(), table.offset};
  }
  out.segmentation_ms = detection.segmentation_ms;
  out.detection_ms = detection.detection_ms;
  for (const ClusterDetection& c : detection.clusters) {
    kgrasp_msgs::Detection d;
    const ClusterInterpretation& ci = c.interpretation;
    d.object = ci.has_candidate ? ci.object : kUnknownObject;
    d.score = ci.has_candidate ? ci.verification.score : 0.0;
    d.pose = ToRosPose(ci.has_candidate ? ci.X_SO : Pose::Identity());
    const std::size_t n = c.indices.size();
    const std::size_t stride =
        std::max<std::size_t>(1, (n + max_cluster_points - 1) / max_cluster_points);
    for (std::size_t k = 0; k < n; k += stride) {
      geometry_msgs::Point p;
      const auto v = cloud.points.col(c.indices[k]);
      p.x = v.x();
      p.y = v.y();
      p.z = v.z();
      d.cluster.push_back(p);
    }
    out.detections.push_back(std::move(d));
  }
  return out;
}

}  // namespace kg::ros_bridge
