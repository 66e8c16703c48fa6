add_library(kg_test_allocation_counter STATIC allocation_counter.cc)
target_include_directories(kg_test_allocation_counter PUBLIC ${PROJECT_SOURCE_DIR})
kg_add_test(seds_ds_test.cc DEPS kg::dynamics kg_test_allocation_counter)
kg_add_test(stability_verification_test.cc DEPS kg::dynamics)
