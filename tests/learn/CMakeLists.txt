kg_add_test(seds_objective_test.cc DEPS kg::seds)
