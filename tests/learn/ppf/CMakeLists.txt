kg_add_test(ppf_model_test.cc DEPS kg::ppf kg::learn_ppf kg_ppf_test_shapes)
