# `kgrasp bench cds`: CDS learned on the shipped reach demos, rolled out from
# random starts with and without pushes, and the controller's step timed.
kg_add_library(NAME bench_cds
  SOURCES cds_benchmark.cc
  PUBLIC_DEPS kg::demos_io kg::viz nlohmann_json::nlohmann_json Eigen3::Eigen
  PRIVATE_DEPS kg::cds kg::dynamics kg::common)
