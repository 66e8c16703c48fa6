#include "ros/hardware/wait.h"

#include <ros/ros.h>

#include <chrono>
#include <sstream>

#include "runtime/common/error.h"

namespace kg::ros_bridge {

void SpinUntil(ros::CallbackQueue& queue, const std::function<bool()>& done, double timeout,
               const std::string& what) {
  const auto t0 = std::chrono::steady_clock::now();
  while (!done()) {
    if (!ros::ok()) throw InputError("ROS shut down while waiting for " + what);
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > timeout) {
      std::ostringstream s;
      s << "timed out after " << timeout << " s waiting for " << what;
      throw InputError(s.str());
    }
    queue.callAvailable(ros::WallDuration(0.01));
  }
}

}  // namespace kg::ros_bridge
