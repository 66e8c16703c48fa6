#pragma once
// The core's detections of one cloud (runtime/perception/cloud_detection.h)
// as a kgrasp_msgs/DetectionArray: per cluster the object (or "unknown"),
// its verification score, X_SO in the cloud's frame and the cluster's
// points (evenly strided to at most max_cluster_points), with the table
// plane.

#include <kgrasp_msgs/DetectionArray.h>

#include "runtime/perception/cloud_detection.h"

namespace kg::ros_bridge {

// `cloud` is the cloud the detection ran on (metres, the frame of
// header.frame_id). Clusters without a candidate pose are "unknown" with an
// identity pose and score 0.
kgrasp_msgs::DetectionArray ToDetectionArray(const CloudDetection& detection,
                                             const PointCloud& cloud,
                                             const std_msgs::Header& header,
                                             int max_cluster_points = 500);

}  // namespace kg::ros_bridge
