# The grasp database pipeline and its figure (the /grasps section's reader
# and writer are runtime/grasp/grasp_set_io.h).
kg_add_library(NAME graspdb
  SOURCES grasp_mesh_check.cc grasp_database.cc grasp_figure.cc
  PUBLIC_DEPS kg::badgr kg::grasp_quality kg::grasp kg::bundle
  PRIVATE_DEPS kg::viz nlohmann_json::nlohmann_json)
