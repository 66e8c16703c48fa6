# ROS 1 (Debian 12's Noetic-generation packages), for the nodes of ros/.
# KG_ROS defaults to ON when roscpp, tf2_ros, actionlib, the message packages
# and the message generators are installed; OFF builds and tests the core
# alone (no file outside ros/ includes ROS).
pkg_check_modules(KG_ROS QUIET IMPORTED_TARGET
  roscpp tf2_ros actionlib actionlib_msgs std_msgs geometry_msgs sensor_msgs trajectory_msgs
  visualization_msgs)
# The generators' Python modules are installed for Debian's interpreter only
# (the pyenv python3 on PATH has none of them).
find_program(KG_ROS_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_file(KG_ROS_GENCPP gen_cpp.py PATHS /usr/lib/gencpp NO_DEFAULT_PATH)
find_file(KG_ROS_GENACTION genaction.py PATHS /usr/lib/actionlib_msgs NO_DEFAULT_PATH)
find_program(KG_ROSCORE roscore)
set(KG_ROS_SHARE /usr/share CACHE PATH "folder of the ROS packages' share folders (std_msgs/msg, gencpp, ...)")
if(KG_ROS_FOUND AND KG_ROS_PYTHON AND KG_ROS_GENCPP AND KG_ROS_GENACTION AND KG_ROSCORE)
  set(_kg_ros_default ON)
else()
  set(_kg_ros_default OFF)
endif()
option(KG_ROS "build the ROS 1 nodes of ros/ and their tests" ${_kg_ros_default})
if(KG_ROS AND NOT _kg_ros_default)
  message(FATAL_ERROR "KG_ROS is ON but ROS 1 is incomplete (roscpp ${KG_ROS_FOUND}, python "
                      "${KG_ROS_PYTHON}, gen_cpp ${KG_ROS_GENCPP}, genaction ${KG_ROS_GENACTION}, "
                      "roscore ${KG_ROSCORE}): run scripts/install_deps.sh")
endif()
message(STATUS "kgrasp: ROS nodes ${KG_ROS}")
