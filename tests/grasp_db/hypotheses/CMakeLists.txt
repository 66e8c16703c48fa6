kg_add_test(grasp_hypotheses_test.cc DEPS kg::grasp_hypotheses)
