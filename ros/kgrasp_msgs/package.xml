<?xml version="1.0"?>
<package format="2">
  <name>kgrasp_msgs</name>
  <version>0.1.0</version>
  <description>kgrasp's messages: detections with the table plane, grasps, the gripper command action, episode results, and the lock-step simulation's step and services.</description>
  <maintainer email="kgrasp@example.invalid">kgrasp</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>actionlib_msgs</depend>
</package>
