kg_add_library(NAME mvbb
  SOURCES convex_hull_2d.cc min_volume_box.cc
  PUBLIC_DEPS kg::grasp Eigen3::Eigen)
