kg_add_test(atomic_file_test.cc DEPS kg::common)
kg_add_test(crc32c_test.cc DEPS kg::common)
kg_add_test(huge_page_heap_test.cc DEPS kg::common)
kg_add_test(bounded_line_test.cc DEPS kg::common)
