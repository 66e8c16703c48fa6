# kg::viz: PNG figures with cairo, for the offline tools, the CLI and the
# benchmarks (never the runtime). It uses nothing else of the project.
kg_add_library(NAME viz
  SOURCES figure.cc
  PUBLIC_DEPS Eigen3::Eigen
  PRIVATE_DEPS PkgConfig::CAIRO)
