#include "ros/perception/cloud_perception.h"

#include <visualization_msgs/MarkerArray.h>

#include "ros/conversions/cloud_conversion.h"
#include "ros/conversions/detection_conversion.h"
#include "ros/conversions/detection_markers.h"
#include "ros/conversions/topics.h"
#include "runtime/common/error.h"
#include "runtime/perception/ppf_model_folder.h"

namespace kg::ros_bridge {

bool CloudPerceptionOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  if (bundles.empty()) return fail("bundles: no folder given");
  if (!viewpoint.allFinite()) return fail("viewpoint must be finite");
  if (max_cluster_points <= 0) return fail("max_cluster_points must be positive");
  return true;
}

CloudPerception::CloudPerception(ros::NodeHandle nh, CloudPerceptionOptions options)
    : nh_(nh), options_(std::move(options)) {
  std::string why;
  KG_CHECK_ARG(options_.IsValid(&why), "invalid CloudPerceptionOptions: ", why);
  models_ = LoadPpfModelFolder(options_.bundles).models;
  detection_.viewpoint = options_.viewpoint;
  detection_.source = nh_.resolveName(kCloudTopic);
  detections_pub_ = nh_.advertise<kgrasp_msgs::DetectionArray>(kDetectionsTopic, 10);
  markers_pub_ = nh_.advertise<visualization_msgs::MarkerArray>(kMarkersTopic, 10);
  cloud_sub_ = nh_.subscribe(kCloudTopic, 1, &CloudPerception::OnCloud, this,
                             ros::TransportHints().tcpNoDelay());
}

kgrasp_msgs::DetectionArray CloudPerception::Detect(const sensor_msgs::PointCloud2& msg) {
  PointCloud cloud;
  FromRosCloud(msg, detection_.source, cloud);
  CloudSegmentation scene = SegmentCloud(std::move(cloud), detection_);
  const PointCloud metres = scene.cloud;
  const CloudDetection r = DetectCloud(models_, std::move(scene), detection_);
  return ToDetectionArray(r, metres, msg.header, options_.max_cluster_points);
}

void CloudPerception::OnCloud(const sensor_msgs::PointCloud2::ConstPtr& msg) {
  try {
    const kgrasp_msgs::DetectionArray d = Detect(*msg);
    detections_pub_.publish(d);
    markers_pub_.publish(DetectionMarkers(d));
  } catch (const InputError& e) {
    ROS_ERROR("%s", e.what());
  }
}

}  // namespace kg::ros_bridge
