kg_add_test(point_cloud_file_test.cc DEPS kg::cloud_io)
kg_add_test(pcd_format_test.cc DEPS kg::cloud_io)
kg_add_test(ply_format_test.cc DEPS kg::cloud_io)
kg_add_test(lzf_test.cc DEPS kg::cloud_io)
# PCL's own readers and writers as the reference (tests may link PCL io).
kg_add_test(pcl_agreement_test.cc DEPS kg::cloud_io kg_pcl_io)
kg_add_test(depth_image_test.cc DEPS kg::cloud_io kg::common)
