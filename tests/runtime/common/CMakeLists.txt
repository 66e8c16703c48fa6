kg_add_test(atomic_file_test.cc DEPS kg::common)
