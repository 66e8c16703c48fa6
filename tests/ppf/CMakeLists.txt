add_library(kg_ppf_test_shapes STATIC test_shapes.cc)
target_include_directories(kg_ppf_test_shapes PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(kg_ppf_test_shapes PUBLIC kg::geometry)

kg_add_test(ppf_feature_test.cc DEPS kg::ppf)
kg_add_test(ppf_hash_table_test.cc DEPS kg::ppf)
kg_add_test(ppf_detector_test.cc DEPS kg::ppf kg::learn_ppf kg_ppf_test_shapes)
