# Order statistics shared by the benchmarks: mean, median and percentiles of
# a sample of measurements.
kg_add_library(NAME bench_stats
  SOURCES sample_stats.cc
  PRIVATE_DEPS kg::common)
