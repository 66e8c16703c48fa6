# ROS 1 nodes as thin adapters over the core (built when KG_ROS is ON, see
# cmake/ros.cmake): the message package, the conversions, the hardware
# adapters, one library per node's work and the node executables. Nothing
# outside this folder includes ROS.
#
# The executables, the launch files and a package.xml land in
# ${KG_ROS_PACKAGE_DIR} (build/ros/kgrasp_ros): with build/ros on
# ROS_PACKAGE_PATH, `roslaunch kgrasp_ros system.launch` finds them.
set(KG_ROS_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/kgrasp_ros)
set(KG_ROS_PACKAGE_DIR ${KG_ROS_PACKAGE_DIR} PARENT_SCOPE)

add_subdirectory(kgrasp_msgs)
add_subdirectory(conversions)
add_subdirectory(hardware)
add_subdirectory(perception)
add_subdirectory(sim_hardware)
add_subdirectory(grasp_task)
add_subdirectory(nodes)

configure_file(package.xml ${KG_ROS_PACKAGE_DIR}/package.xml COPYONLY)
file(GLOB _launch CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/launch/*.launch)
foreach(_f ${_launch})
  get_filename_component(_n ${_f} NAME)
  configure_file(${_f} ${KG_ROS_PACKAGE_DIR}/launch/${_n} COPYONLY)
endforeach()
