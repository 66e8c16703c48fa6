kg_add_test(cds_benchmark_test.cc DEPS kg::bench_cds kg::common kg::testing)
