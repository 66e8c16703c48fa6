// perception: PointCloud2 on camera/depth/points in, kgrasp_msgs/DetectionArray
// on detections and a MarkerArray on detection_markers out
// (ros/perception/cloud_perception.h). Parameters: ~bundles (folder),
// ~viewpoint ([x, y, z], the sensor origin in the cloud's frame),
// ~max_cluster_points.

#include <ros/ros.h>

#include <exception>
#include <vector>

#include "ros/perception/cloud_perception.h"

int main(int argc, char** argv) {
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
