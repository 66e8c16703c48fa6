kg_add_test(grasp_quality_test.cc DEPS kg::grasp_quality)
