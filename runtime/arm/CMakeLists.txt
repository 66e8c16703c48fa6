# Arm kinematics: the KUKA LWR 4 model, FK and Jacobian through orocos KDL,
# joint-limit-aware IK and reachability.
kg_add_library(NAME arm
  SOURCES arm_model.cc kuka_lwr4.cc arm_kinematics.cc ik_solver.cc kdl_lma_ik.cc safety_limits.cc
  PUBLIC_DEPS kg::hardware kg::geometry
  PRIVATE_DEPS ${orocos_kdl_LIBRARIES})
