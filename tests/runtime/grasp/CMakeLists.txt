kg_add_test(grasp_set_test.cc DEPS kg::grasp kg_hdf5)
kg_add_test(lift_rule_test.cc DEPS kg::grasp kg::models)
