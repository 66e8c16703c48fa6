kg_add_test(cds_learner_test.cc DEPS kg::cds kg::testing)
kg_add_test(cds_plot_test.cc DEPS kg::cds kg::testing)
