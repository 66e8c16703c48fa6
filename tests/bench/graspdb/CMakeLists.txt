kg_add_test(graspdb_benchmark_test.cc DEPS kg::bench_graspdb kg::common)
