kg_add_library(NAME geometry
  SOURCES pose.cc symmetry.cc triangle_mesh.cc
  PUBLIC_DEPS kg::common Eigen3::Eigen)
