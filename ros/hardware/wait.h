#pragma once
// Waiting for messages on one callback queue, single-threaded: the
// callbacks run on the waiting thread, in the order their messages came.

#include <ros/callback_queue.h>

#include <functional>
#include <string>

namespace kg::ros_bridge {

// Calls the queue's callbacks until `done()` holds. Throws kg::InputError
// "timed out after T s waiting for <what>" when `timeout` seconds of wall
// time pass first, or "ROS shut down while waiting for <what>" when the
// node is shut down.
void SpinUntil(ros::CallbackQueue& queue, const std::function<bool()>& done, double timeout,
               const std::string& what);

}  // namespace kg::ros_bridge
