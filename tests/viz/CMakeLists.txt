kg_add_test(figure_test.cc DEPS kg::viz)
