kg_add_test(kitchenware_test.cc DEPS kg::models)
kg_add_test(convex_pieces_test.cc DEPS kg::models)
kg_add_test(mesh_import_test.cc DEPS kg::models)
kg_add_test(models_cli_test.cc DEPS kg::models kg::bundle nlohmann_json::nlohmann_json)
# The CLI test runs the kgrasp executable: build it first.
add_dependencies(models_cli_test kgrasp)
