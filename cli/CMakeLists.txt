# The `kgrasp` executable: main.cc plus one cmd_*.cc per subcommand, each a
# thin layer that parses arguments, calls the libraries and prints.
file(GLOB KG_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(kgrasp ${KG_CLI_SOURCES})
target_compile_options(kgrasp PRIVATE ${KG_WARNINGS})
target_include_directories(kgrasp PRIVATE ${PROJECT_SOURCE_DIR})
# The CLI links every kg_* library (collected by kg_add_library).
get_property(KG_ALL_LIBRARIES GLOBAL PROPERTY KG_LIBRARIES)
target_link_libraries(kgrasp PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json ${KG_ALL_LIBRARIES})
set_target_properties(kgrasp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
