kg_add_library(NAME badgr
  SOURCES projection_cut.cc box_decomposition.cc
  PUBLIC_DEPS kg::mvbb kg::geometry)
