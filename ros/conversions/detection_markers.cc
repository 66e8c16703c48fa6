#include "ros/conversions/detection_markers.h"

#include <cmath>
#include <cstdio>

#include "ros/conversions/pose_conversion.h"
#include "runtime/perception/cluster_interpretation.h"

namespace kg::ros_bridge {
namespace {

std_msgs::ColorRGBA Colour(bool known) {
  std_msgs::ColorRGBA c;
  c.r = known ? 0.1f : 0.6f;
  c.g = known ? 0.8f : 0.6f;
  c.b = known ? 0.2f : 0.6f;
  c.a = 1.0f;
  return c;
}

}  // namespace

visualization_msgs::MarkerArray DetectionMarkers(const kgrasp_msgs::DetectionArray& detections) {
  visualization_msgs::MarkerArray out;
  visualization_msgs::Marker clear;
  clear.header = detections.header;
  clear.action = visualization_msgs::Marker::DELETEALL;
  out.markers.push_back(clear);
  int id = 0;
  for (const kgrasp_msgs::Detection& d : detections.detections) {
    const bool known = d.object != kUnknownObject;
    visualization_msgs::Marker points;
    points.header = detections.header;
    points.ns = "clusters";
    points.id = id;
    points.type = visualization_msgs::Marker::POINTS;
    points.action = visualization_msgs::Marker::ADD;
    points.pose.orientation.w = 1.0;
    points.scale.x = points.scale.y = 0.004;
    points.color = Colour(known);
    points.points = d.cluster;
    out.markers.push_back(points);
    if (known) {
      visualization_msgs::Marker axis;
      axis.header = detections.header;
      axis.ns = "axes";
      axis.id = id;
      axis.type = visualization_msgs::Marker::ARROW;
      axis.action = visualization_msgs::Marker::ADD;
      const Pose X_OA =
          MakePose(AxisAngle(Eigen::Vector3d::UnitY(), -M_PI / 2), Eigen::Vector3d::Zero());
      axis.pose = ToRosPose(FromRosPose(d.pose) * X_OA);  // the arrow's x: the object's z
      axis.scale.x = 0.15;
      axis.scale.y = axis.scale.z = 0.008;
      axis.color = Colour(true);
      out.markers.push_back(axis);
    }
    visualization_msgs::Marker text;
    text.header = detections.header;
    text.ns = "labels";
    text.id = id;
    text.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
    text.action = visualization_msgs::Marker::ADD;
    text.pose = d.pose;
    if (!known && !d.cluster.empty()) {
      text.pose.position = d.cluster.front();
      text.pose.orientation = geometry_msgs::Quaternion();
      text.pose.orientation.w = 1.0;
    }
    char label[96];
    std::snprintf(label, sizeof label, "%s %.2f", d.object.c_str(), d.score);
    text.text = label;
    text.scale.z = 0.03;
    text.color = Colour(known);
    out.markers.push_back(text);
    ++id;
  }
  return out;
}

}  // namespace kg::ros_bridge
