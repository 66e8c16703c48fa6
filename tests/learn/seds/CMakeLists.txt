kg_add_test(seds_objective_test.cc DEPS kg::seds)
kg_add_test(seds_learner_test.cc DEPS kg::seds)
kg_add_test(seds_plot_test.cc DEPS kg::seds)
