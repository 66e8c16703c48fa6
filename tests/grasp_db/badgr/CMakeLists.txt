kg_add_test(box_decomposition_test.cc DEPS kg::badgr)
