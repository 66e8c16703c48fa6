# kg::viz: PNG figures with cairo, for the CLI and benchmarks (not the runtime).
kg_add_library(NAME viz
  SOURCES figure.cc
  PUBLIC_DEPS kg::common Eigen3::Eigen
  PRIVATE_DEPS PkgConfig::CAIRO)
