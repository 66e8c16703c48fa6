// grasp_task: runs ~episodes episodes of the grasping state machine over the
// hardware topics against sim_hardware (ros/grasp_task/grasp_task.h), each
// result on episode_result and one line on stdout, then a summary: successes
// and the wall-clock latency from the cloud's arrival to the first arm
// command (median, p95). Parameters: ~bundles (folder), ~episodes (1),
// ~first_episode (0), ~reach (cds|line), ~timeout (s). Exits 0 when every
// episode succeeded, 4 when one failed, 1 on an error.

#include <ros/ros.h>

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <exception>
#include <vector>

#include "ros/grasp_task/grasp_task.h"
#include "runtime/common/huge_page_heap.h"

namespace {

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(q * (v.size() - 1) + 0.5)];
}

}  // namespace

int main(int argc, char** argv) {
  // Every camera frame is a 4.9 MB message (the transport's buffer, the
  // deserialised message, the converted cloud): on this VM each first touch
  // of a 4 KiB page costs about 20 us, 25-70 ms a frame when the allocator
  // hands fresh mappings out. The heap is grown once on huge pages and freed
  // blocks are reused (it never shrinks: the node's working set is bounded).
  kg::ReserveHugePageHeap(std::size_t{256} << 20);
  ros::init(argc, argv, "grasp_task");
  ros::NodeHandle nh, params("~");
  kg::ros_bridge::GraspTaskOptions options;
  params.getParam("bundles", options.bundles);
  params.getParam("reach", options.reach);
  params.getParam("timeout", options.timeout);
  int episodes = 1, first = 0;
  params.getParam("episodes", episodes);
  params.getParam("first_episode", first);
  try {
    kg::ros_bridge::GraspTask task(nh, options);
    int successes = 0;
    std::vector<double> latency, added, conversion;
    for (int k = first; k < first + episodes && ros::ok(); ++k) {
      const kg::ros_bridge::TaskEpisode e = task.RunEpisode(k);
      successes += e.success;
      if (e.link.cloud_to_command_ms >= 0) {
        latency.push_back(e.link.cloud_to_command_ms);
        added.push_back(e.link.ros_added_ms);
        conversion.push_back(e.link.conversion_ms);
      }
      std::printf(
          "episode %3d %-10s %-7s %-22s cloud->command %6.1f ms (core perception %5.1f, "
          "ROS added %5.2f: dispatch %5.2f, conversion %4.2f)  %s\n",
          k, e.object.c_str(), e.success ? "SUCCESS" : "FAILURE", e.cause.c_str(),
          e.link.cloud_to_command_ms, e.pipeline.perception_ms, e.link.ros_added_ms,
          e.link.dispatch_ms, e.link.conversion_ms, e.detail.c_str());
      std::fflush(stdout);
    }
    std::printf(
        "over ROS: %d/%d succeeded (%.1f %%); cloud arrival -> first arm command median %.1f ms, "
        "p95 %.1f ms; of it ROS added (receipt to frame, goals and command sent) median %.2f ms, "
        "p95 %.2f ms; "
        "cloud conversion median %.2f ms\n",
        successes, episodes, 100.0 * successes / std::max(1, episodes), Quantile(latency, 0.5),
        Quantile(latency, 0.95), Quantile(added, 0.5), Quantile(added, 0.95),
        Quantile(conversion, 0.5));
    // The publisher's queue goes out on roscpp's threads: give the last
    // result time to leave before the process ends.
    ros::WallDuration(0.5).sleep();
    return successes == episodes ? 0 : 4;
  } catch (const std::exception& e) {
    ROS_FATAL("grasp_task: %s", e.what());
    std::fprintf(stderr, "grasp_task: %s\n", e.what());
    return 1;
  }
}
