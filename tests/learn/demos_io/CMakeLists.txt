kg_add_test(demo_csv_test.cc DEPS kg::demos_io)
kg_add_test(demo_clean_test.cc DEPS kg::demos_io)
