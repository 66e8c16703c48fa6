kg_add_test(table_top_segmenter_test.cc DEPS kg::segmentation kg::camera kg::scene kg_ppf_test_shapes)
