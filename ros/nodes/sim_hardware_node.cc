// sim_hardware: the simulated Xtion, LWR 4 and WSG 50 behind the topics a
// real robot's drivers would offer, in lock step
// (ros/sim_hardware/sim_hardware.h). Parameters: ~bundles (folder),
// ~objects ([mug, wine_glass]), ~seed (1): the scenes of `kgrasp experiment
// --objects ... --seed ...`.

#include <ros/ros.h>

#include <cstddef>
#include <exception>

#include "ros/sim_hardware/sim_hardware.h"
#include "runtime/common/huge_page_heap.h"

int main(int argc, char** argv) {
  // Every camera frame is a 4.9 MB message (the transport's buffer, the
  // deserialised message, the converted cloud): on this VM each first touch
  // of a 4 KiB page costs about 20 us, 25-70 ms a frame when the allocator
  // hands fresh mappings out. The heap is grown once on huge pages and freed
  // blocks are reused (it never shrinks: the node's working set is bounded).
  kg::ReserveHugePageHeap(std::size_t{256} << 20);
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
