kg_add_test(layering_test.cc)
target_compile_definitions(layering_test PRIVATE KG_TARGET_MANIFEST="${CMAKE_BINARY_DIR}/kg_targets.txt")
