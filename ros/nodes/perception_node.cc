// perception: PointCloud2 on camera/depth/points in, kgrasp_msgs/DetectionArray
// on detections and a MarkerArray on detection_markers out
// (ros/perception/cloud_perception.h). Parameters: ~bundles (folder),
// ~viewpoint ([x, y, z], the sensor origin in the cloud's frame),
// ~max_cluster_points.

#include <ros/ros.h>

#include <cstddef>
#include <exception>
#include <vector>

#include "ros/perception/cloud_perception.h"
#include "runtime/common/huge_page_heap.h"

int main(int argc, char** argv) {
  // Every camera frame is a 4.9 MB message (the transport's buffer, the
  // deserialised message, the converted cloud): on this VM each first touch
  // of a 4 KiB page costs about 20 us, 25-70 ms a frame when the allocator
  // hands fresh mappings out. The heap is grown once on huge pages and freed
  // blocks are reused (it never shrinks: the node's working set is bounded).
  kg::ReserveHugePageHeap(std::size_t{256} << 20);
  ros::init(argc, argv, "perception");
  ros::NodeHandle nh, params("~");
  kg::ros_bridge::CloudPerceptionOptions options;
  params.getParam("bundles", options.bundles);
  std::vector<double> viewpoint{0, 0, 0};
  params.getParam("viewpoint", viewpoint);
  params.getParam("max_cluster_points", options.max_cluster_points);
  if (viewpoint.size() != 3) {
    ROS_FATAL("~viewpoint: expected [x, y, z]");
    return 2;
  }
  options.viewpoint = Eigen::Vector3d(viewpoint[0], viewpoint[1], viewpoint[2]).cast<float>();
  try {
    kg::ros_bridge::CloudPerception perception(nh, options);
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("perception: %s", e.what());
    return 1;
  }
  return 0;
}
