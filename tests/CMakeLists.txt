# Tests: tests/<module>/foo_test.cc, one executable each, registered by
# kg_add_test() (cmake/kg.cmake) from each folder's CMakeLists.txt.
add_library(kg_testing STATIC testing/test_paths.cc)
add_library(kg::testing ALIAS kg_testing)
target_include_directories(kg_testing PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(kg_testing PRIVATE
  KG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  KG_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
target_link_libraries(kg_testing PUBLIC GTest::gtest)
kg_add_subdirectories()
