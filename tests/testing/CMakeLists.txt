# Helpers shared by the tests: paths to shipped and shared files, the
# allocation counter, and test shapes for PPF and grasp-database tests.
add_library(kg_testing STATIC test_paths.cc)
add_library(kg::testing ALIAS kg_testing)
target_include_directories(kg_testing PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(kg_testing PRIVATE
  KG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  KG_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
target_link_libraries(kg_testing PUBLIC GTest::gtest)

add_library(kg_test_allocation_counter STATIC allocation_counter.cc)
target_include_directories(kg_test_allocation_counter PUBLIC ${PROJECT_SOURCE_DIR})

add_library(kg_ppf_test_shapes STATIC ppf_test_shapes.cc)
target_include_directories(kg_ppf_test_shapes PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(kg_ppf_test_shapes PUBLIC kg::geometry)

add_library(kg_test_cli STATIC cli_run.cc)
target_include_directories(kg_test_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(kg_test_cli PRIVATE KG_CLI="$<TARGET_FILE:kgrasp>")
