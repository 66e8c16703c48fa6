# Tests: tests/<folder>/<thing>_test.cc mirrors the code's <folder>/<thing>,
# one executable each, registered by kg_add_test() (cmake/kg.cmake) from each
# folder's CMakeLists.txt.
kg_add_subdirectories()
