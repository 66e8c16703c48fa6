kg_add_test(bundle_corruption_test.cc DEPS kg::bench_corruption kg::bundle_compiler kg::common kg::testing)
