#pragma once
// The perception node's work: each PointCloud2 on the camera topic through
// the core's detection (runtime/perception/cloud_detection.h, as `kgrasp
// detect` runs it: table-top segmentation, PPF detection per cluster, the
// decision per cluster), published as a kgrasp_msgs/DetectionArray (poses
// and points in the cloud's frame, with the table plane) and a
// visualization_msgs/MarkerArray. Organised and unorganised clouds alike.

#include <kgrasp_msgs/DetectionArray.h>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "runtime/perception/cloud_detection.h"
#include "runtime/ppf/ppf_model.h"

namespace kg::ros_bridge {

struct CloudPerceptionOptions {
  std::string bundles;  // folder of model bundles (every *.h5 with a ppf section)
  Eigen::Vector3f viewpoint = Eigen::Vector3f::Zero();  // sensor origin in the cloud's frame, m
  int max_cluster_points = 500;  // points of each cluster in the message (strided)
  bool IsValid(std::string* error) const;
};

class CloudPerception {
 public:
  // Loads the models and subscribes/advertises in `nh`'s namespace. Throws
  // kg::ArgumentError for invalid options, kg::InputError for a bad bundle
  // folder.
  CloudPerception(ros::NodeHandle nh, CloudPerceptionOptions options);
  // The detections of one cloud (also what the subscriber publishes).
  // Throws kg::InputError for a cloud the conversion or the detection
  // refuses (naming the topic).
  kgrasp_msgs::DetectionArray Detect(const sensor_msgs::PointCloud2& msg);

 private:
  void OnCloud(const sensor_msgs::PointCloud2::ConstPtr& msg);

  ros::NodeHandle nh_;
  CloudPerceptionOptions options_;
  std::vector<std::shared_ptr<const PpfModel>> models_;
  CloudDetectionOptions detection_;
  ros::Subscriber cloud_sub_;
  ros::Publisher detections_pub_, markers_pub_;
};

}  // namespace kg::ros_bridge
