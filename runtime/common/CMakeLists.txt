kg_add_library(NAME common
  SOURCES hash.cc
  PUBLIC_DEPS Eigen3::Eigen)
