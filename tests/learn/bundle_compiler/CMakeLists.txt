kg_add_test(voxel_convex_pieces_test.cc DEPS kg::bundle_compiler kg::models)
