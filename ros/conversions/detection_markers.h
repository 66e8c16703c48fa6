#pragma once
// A kgrasp_msgs/DetectionArray drawn for rviz: per detection its cluster's
// points, the object frame's z axis as an arrow and its name and score as
// text; known objects green, unknown ones grey.

#include <kgrasp_msgs/DetectionArray.h>
#include <visualization_msgs/MarkerArray.h>

namespace kg::ros_bridge {

// Starts with a DELETEALL marker, so the previous cloud's markers go.
visualization_msgs::MarkerArray DetectionMarkers(const kgrasp_msgs::DetectionArray& detections);

}  // namespace kg::ros_bridge
