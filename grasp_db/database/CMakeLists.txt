# The grasp database pipeline, the /grasps bundle writer and the figure.
kg_add_library(NAME graspdb
  SOURCES grasp_mesh_check.cc grasp_database.cc grasp_set_writer.cc grasp_figure.cc
  PUBLIC_DEPS kg::badgr kg::grasp_quality kg::grasp kg::bundle
  PRIVATE_DEPS kg::viz nlohmann_json::nlohmann_json)
