kg_add_test(point_cloud_file_test.cc DEPS kg::cloud_io)
