// Built when KG_ROS is OFF: the ROS tests are reported as skipped.

#include <gtest/gtest.h>

TEST(RosNodes, SkippedWithoutRos) {
  GTEST_SKIP()
      << "KG_ROS is OFF (ROS 1 not installed): the ROS nodes and their tests are not built";
}
