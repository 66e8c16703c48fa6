<?xml version="1.0"?>
<package format="2">
  <name>kgrasp_ros</name>
  <version>0.1.0</version>
  <description>kgrasp's ROS 1 nodes: perception, sim_hardware and grasp_task, thin adapters over the ROS-free core.</description>
  <maintainer email="kgrasp@example.invalid">kgrasp</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>sensor_msgs</depend>
  <depend>trajectory_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>actionlib</depend>
  <depend>tf2_ros</depend>
  <depend>kgrasp_msgs</depend>
</package>
