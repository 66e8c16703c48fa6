# Messages <-> core types: clouds, poses, joint states, detections, markers.
kg_add_library(NAME ros_conversions
  SOURCES cloud_conversion.cc pose_conversion.cc joint_state_conversion.cc detection_conversion.cc
          detection_markers.cc
  PUBLIC_DEPS kg::ros_msgs kg::perception kg::hardware kg::geometry
  PRIVATE_DEPS kg::common)
