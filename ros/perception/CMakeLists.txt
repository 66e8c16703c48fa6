# The perception node's work: clouds through the core's detection.
kg_add_library(NAME ros_perception
  SOURCES cloud_perception.cc
  PUBLIC_DEPS kg::ros_conversions kg::perception kg::ppf
  PRIVATE_DEPS kg::common)
