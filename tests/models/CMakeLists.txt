kg_add_test(kitchenware_test.cc DEPS kg::models)
kg_add_test(convex_pieces_test.cc DEPS kg::models)
kg_add_test(mesh_import_test.cc DEPS kg::models)
