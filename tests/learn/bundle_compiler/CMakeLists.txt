kg_add_test(shell_convex_pieces_test.cc DEPS kg::bundle_compiler kg::models)
kg_add_test(piece_fit_test.cc DEPS kg::bundle_compiler kg::models)
kg_add_test(cloud_bundle_compiler_test.cc DEPS kg::bundle_compiler kg::models kg::perception kg::pipeline kg::cloud_io kg::bundle)
kg_add_test(surface_queries_test.cc DEPS kg::bundle_compiler kg::models)
