kg_add_test(lasa_benchmark_test.cc DEPS kg::bench_lasa kg::testing)
