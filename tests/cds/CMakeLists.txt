kg_add_test(cds_controller_test.cc DEPS kg::dynamics kg::testing kg_test_allocation_counter)
kg_add_test(cds_learner_test.cc DEPS kg::cds kg::testing)
