# The simulated hardware as ROS drivers present it (lock step).
kg_add_library(NAME ros_sim_hardware
  SOURCES sim_hardware.cc
  PUBLIC_DEPS kg::ros_conversions kg::bench_experiment kg::sim_episode kg::pipeline
  PRIVATE_DEPS kg::arm kg::common)
