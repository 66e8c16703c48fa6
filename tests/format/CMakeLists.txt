# The committed .clang-format holds for every C++ file of the tree.
find_program(CLANG_FORMAT NAMES clang-format clang-format-14 REQUIRED)
add_test(NAME FormatTest.TreeIsClangFormatted
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DCLANG_FORMAT=${CLANG_FORMAT}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_format.cmake)
