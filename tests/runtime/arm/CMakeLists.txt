kg_add_test(arm_kinematics_test.cc DEPS kg::arm)
kg_add_test(ik_solver_test.cc DEPS kg::arm)
