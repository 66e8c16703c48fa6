kg_add_test(sim_world_test.cc DEPS kg::sim_physics kg::models)
kg_add_test(grasp_trial_test.cc DEPS kg::sim_physics kg::models)
kg_add_test(mug_cavity_test.cc DEPS kg::sim_physics kg::models)
kg_add_test(shipped_grasps_test.cc DEPS kg::sim_physics kg::models kg::graspdb kg::bundle_compiler)
