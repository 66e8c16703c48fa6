kg_add_test(table_top_segmenter_test.cc DEPS kg::segmentation kg::sim_camera kg::sim_scene kg_ppf_test_shapes)
