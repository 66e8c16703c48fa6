kg_add_test(demo_csv_test.cc DEPS kg::demos_io)
