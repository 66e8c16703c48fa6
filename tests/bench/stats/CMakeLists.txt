kg_add_test(sample_stats_test.cc DEPS kg::bench_stats kg::common)
