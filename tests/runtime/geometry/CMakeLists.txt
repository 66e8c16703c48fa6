kg_add_test(triangle_mesh_test.cc DEPS kg::geometry)
kg_add_test(pose_test.cc DEPS kg::geometry)
