# Tests of the ROS nodes (ros/): the conversions, and the nodes against a
# live roscore each test process starts itself. Without ROS (KG_ROS OFF)
# one test reports them skipped.
if(NOT KG_ROS)
  kg_add_test(ros_disabled_test.cc)
  return()
endif()

add_library(kg_test_ros_process STATIC ros_process.cc)
target_include_directories(kg_test_ros_process PUBLIC ${PROJECT_SOURCE_DIR})

kg_add_test(ros_conversions_test.cc DEPS kg::ros_conversions)
kg_add_test(ros_nodes_test.cc DEPS kg::ros_hardware kg::bundle_compiler kg_test_ros_process TIMEOUT 400)
target_compile_definitions(ros_nodes_test PRIVATE
  KG_ROS_PACKAGE_DIR="${KG_ROS_PACKAGE_DIR}"
  KG_ROS_TEST_BUNDLES="${CMAKE_CURRENT_BINARY_DIR}/bundles")
add_dependencies(ros_nodes_test kgrasp_ros_perception kgrasp_ros_sim_hardware kgrasp_ros_grasp_task)
