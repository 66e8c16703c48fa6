# Demonstration files: the CSV reader/writer and the smoothing differentiator.
kg_add_library(NAME demos_io
  SOURCES demo_set.cc demo_csv.cc differentiate.cc
  PUBLIC_DEPS kg::common Eigen3::Eigen)
