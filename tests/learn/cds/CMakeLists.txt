kg_add_test(cds_learner_test.cc DEPS kg::cds kg::testing)
