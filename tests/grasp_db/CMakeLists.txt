kg_add_test(min_volume_box_test.cc DEPS kg::mvbb)
kg_add_test(box_decomposition_test.cc DEPS kg::badgr)
kg_add_test(grasp_hypotheses_test.cc DEPS kg::grasp_hypotheses)
kg_add_test(grasp_database_test.cc DEPS kg::graspdb kg::models)
