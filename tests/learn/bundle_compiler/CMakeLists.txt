kg_add_test(voxel_convex_pieces_test.cc DEPS kg::bundle_compiler kg::models)
kg_add_test(cloud_bundle_compiler_test.cc DEPS kg::bundle_compiler kg::models kg::perception kg::pipeline kg::cloud_io kg::bundle)
