kg_add_test(cds_controller_test.cc DEPS kg::dynamics kg::testing kg_test_allocation_counter)
kg_add_test(seds_ds_test.cc DEPS kg::dynamics kg_test_allocation_counter)
kg_add_test(stability_verification_test.cc DEPS kg::dynamics)
kg_add_test(lpvds_model_test.cc DEPS kg::dynamics)
