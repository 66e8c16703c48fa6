# The grasp_task node's work: the core's state machine over the hardware topics.
kg_add_library(NAME ros_grasp_task
  SOURCES grasp_task.cc
  PUBLIC_DEPS kg::ros_hardware kg::pipeline
  PRIVATE_DEPS kg::arm kg::common)
