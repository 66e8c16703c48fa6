# The LASA handwriting benchmark of the SEDS learner (read from
# ../shared/data/lasa, never copied).
kg_add_library(NAME bench_lasa
  SOURCES lasa_benchmark.cc
  PUBLIC_DEPS kg::seds kg::demos_io kg::dynamics
  PRIVATE_DEPS kg::common Threads::Threads)
