kg_add_test(min_volume_box_test.cc DEPS kg::mvbb)
