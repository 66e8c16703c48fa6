# Hardware interfaces (camera, arm, gripper): headers only.
add_library(kg_hardware INTERFACE)
add_library(kg::hardware ALIAS kg_hardware)
target_link_libraries(kg_hardware INTERFACE kg::geometry)
