kg_add_library(NAME grasp
  SOURCES oriented_box.cc wsg50_geometry.cc grasp_set.cc grasp_set_io.cc lift_rule.cc
  PUBLIC_DEPS kg::geometry kg::bundle)
