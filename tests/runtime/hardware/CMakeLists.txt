kg_add_test(camera_test.cc DEPS kg::hardware)
