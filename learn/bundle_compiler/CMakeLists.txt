# The bundle compiler: PPF model, grasp database, reaching dynamics and
# collision geometry of one object built into one model bundle, cached by
# source hash; the yaw-robustness filter of symmetric objects' grasps; and
# the voxel convex decomposition for imported meshes; detection-only bundles
# from a point cloud.
kg_add_library(NAME bundle_compiler
  SOURCES voxel_convex_pieces.cc yaw_robust_grasps.cc bundle_compiler.cc cloud_bundle_compiler.cc
  PUBLIC_DEPS kg::learn_ppf kg::cloud_io kg::graspdb kg::cds kg::models kg::bundle kg::geometry
  PRIVATE_DEPS kg::grasp_hypotheses kg::grasp kg::demos_io kg::dynamics kg::common nlohmann_json::nlohmann_json)
