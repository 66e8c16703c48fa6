// sim_hardware: the simulated Xtion, LWR 4 and WSG 50 behind the topics a
// real robot's drivers would offer, in lock step
// (ros/sim_hardware/sim_hardware.h). Parameters: ~bundles (folder),
// ~objects ([mug, wine_glass]), ~seed (1): the scenes of `kgrasp experiment
// --objects ... --seed ...`.

#include <ros/ros.h>

#include <exception>

#include "ros/sim_hardware/sim_hardware.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "sim_hardware");
  ros::NodeHandle nh, params("~");
  kg::ros_bridge::SimHardwareOptions options;
  params.getParam("bundles", options.bundles);
  params.getParam("objects", options.objects);
  int seed = static_cast<int>(options.seed);
  params.getParam("seed", seed);
  options.seed = static_cast<unsigned>(seed);
  try {
    kg::ros_bridge::SimHardware hardware(nh, options);
    hardware.Spin();
  } catch (const std::exception& e) {
    ROS_FATAL("sim_hardware: %s", e.what());
    return 1;
  }
  return 0;
}
