# kgrasp_msgs: the project's ROS message package, generated inside the
# project's build by the ROS generators themselves (genaction.py for the
# action, gen_cpp.py for every message and service), run by Debian's
# /usr/bin/python3 (the generators' modules are installed for it only).
# Headers land in ${KG_ROS_MSGS_INCLUDE}/kgrasp_msgs/; the interface target
# kg::ros_msgs carries that include folder and the ROS message headers.

set(_gen ${CMAKE_CURRENT_BINARY_DIR}/gen)
set(KG_ROS_MSGS_INCLUDE ${_gen}/include)
file(MAKE_DIRECTORY ${KG_ROS_MSGS_INCLUDE}/kgrasp_msgs ${_gen}/msg)

file(GLOB _msgs RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/msg CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/msg/*.msg)
file(GLOB _srvs RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/srv CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/srv/*.srv)
file(GLOB _actions CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/action/*.action)

# An action is seven messages (Action, ActionGoal, ActionResult,
# ActionFeedback, Goal, Result, Feedback); genaction.py writes them.
set(_action_msgs "")
foreach(_a ${_actions})
  get_filename_component(_name ${_a} NAME_WE)
  set(_parts Action ActionGoal ActionResult ActionFeedback Goal Result Feedback)
  set(_outs "")
  foreach(_p ${_parts})
    list(APPEND _outs ${_gen}/msg/${_name}${_p}.msg)
    list(APPEND _action_msgs ${_name}${_p}.msg)
  endforeach()
  add_custom_command(
    OUTPUT ${_outs}
    COMMAND ${KG_ROS_PYTHON} ${KG_ROS_GENACTION} -o ${_gen}/msg ${_a}
    DEPENDS ${_a}
    COMMENT "kgrasp_msgs: genaction ${_name}.action"
    VERBATIM)
endforeach()

set(_all_msg_files "")
foreach(_m ${_msgs})
  list(APPEND _all_msg_files ${CMAKE_CURRENT_SOURCE_DIR}/msg/${_m})
endforeach()
foreach(_m ${_action_msgs})
  list(APPEND _all_msg_files ${_gen}/msg/${_m})
endforeach()

set(_include_flags
  -Ikgrasp_msgs:${CMAKE_CURRENT_SOURCE_DIR}/msg -Ikgrasp_msgs:${_gen}/msg
  -Istd_msgs:${KG_ROS_SHARE}/std_msgs/msg -Igeometry_msgs:${KG_ROS_SHARE}/geometry_msgs/msg
  -Iactionlib_msgs:${KG_ROS_SHARE}/actionlib_msgs/msg)

# gen_cpp.py hashes a message together with every message it uses, so each
# header depends on all of the package's definitions.
set(_headers "")
foreach(_f ${_all_msg_files} )
  get_filename_component(_name ${_f} NAME_WE)
  list(APPEND _headers ${KG_ROS_MSGS_INCLUDE}/kgrasp_msgs/${_name}.h)
  add_custom_command(
    OUTPUT ${KG_ROS_MSGS_INCLUDE}/kgrasp_msgs/${_name}.h
    COMMAND ${KG_ROS_PYTHON} ${KG_ROS_GENCPP} ${_f} -p kgrasp_msgs -o ${KG_ROS_MSGS_INCLUDE}/kgrasp_msgs
            -e ${KG_ROS_SHARE}/gencpp ${_include_flags}
    DEPENDS ${_all_msg_files}
    COMMENT "kgrasp_msgs: gencpp ${_name}"
    VERBATIM)
endforeach()
foreach(_s ${_srvs})
  get_filename_component(_name ${_s} NAME_WE)
  list(APPEND _headers ${KG_ROS_MSGS_INCLUDE}/kgrasp_msgs/${_name}.h
                       ${KG_ROS_MSGS_INCLUDE}/kgrasp_msgs/${_name}Request.h
                       ${KG_ROS_MSGS_INCLUDE}/kgrasp_msgs/${_name}Response.h)
  add_custom_command(
    OUTPUT ${KG_ROS_MSGS_INCLUDE}/kgrasp_msgs/${_name}.h
           ${KG_ROS_MSGS_INCLUDE}/kgrasp_msgs/${_name}Request.h
           ${KG_ROS_MSGS_INCLUDE}/kgrasp_msgs/${_name}Response.h
    COMMAND ${KG_ROS_PYTHON} ${KG_ROS_GENCPP} ${CMAKE_CURRENT_SOURCE_DIR}/srv/${_s} -p kgrasp_msgs
            -o ${KG_ROS_MSGS_INCLUDE}/kgrasp_msgs -e ${KG_ROS_SHARE}/gencpp ${_include_flags}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/srv/${_s} ${_all_msg_files}
    COMMENT "kgrasp_msgs: gencpp ${_name}.srv"
    VERBATIM)
endforeach()

add_custom_target(kg_ros_msgs_gen DEPENDS ${_headers})
add_library(kg_ros_msgs INTERFACE)
add_library(kg::ros_msgs ALIAS kg_ros_msgs)
add_dependencies(kg_ros_msgs kg_ros_msgs_gen)
target_include_directories(kg_ros_msgs SYSTEM INTERFACE ${KG_ROS_MSGS_INCLUDE})
target_link_libraries(kg_ros_msgs INTERFACE PkgConfig::KG_ROS)
