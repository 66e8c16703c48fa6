# The node executables: each parses its parameters, builds one adapter and spins.
function(kg_add_ros_node NAME)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  add_executable(kgrasp_ros_${NAME} ${NAME}_node.cc)
  set_target_properties(kgrasp_ros_${NAME} PROPERTIES OUTPUT_NAME ${NAME}
                        RUNTIME_OUTPUT_DIRECTORY ${KG_ROS_PACKAGE_DIR})
  target_compile_options(kgrasp_ros_${NAME} PRIVATE ${KG_WARNINGS})
  target_link_libraries(kgrasp_ros_${NAME} PRIVATE ${ARG_DEPS})
endfunction()

kg_add_ros_node(perception DEPS kg::ros_perception kg::common)
kg_add_ros_node(sim_hardware DEPS kg::ros_sim_hardware kg::common)
kg_add_ros_node(grasp_task DEPS kg::ros_grasp_task kg::common)
