# The bundle compiler: PPF model, grasp database, reaching dynamics and
# collision geometry of one object built into one model bundle, cached by
# source hash; the yaw-robustness filter of symmetric objects' grasps; the
# shell convex decomposition for imported meshes and its two-way measure
# (CGAL's AABB tree, header-only, for the surface queries); detection-only
# bundles from a point cloud.
find_package(CGAL 5 REQUIRED)
kg_add_library(NAME bundle_compiler
  SOURCES parallel_for.cc face_grid.cc surface_queries.cc piece_fit.cc shell_convex_pieces.cc pieces_figure.cc
          yaw_robust_grasps.cc bundle_compiler.cc cloud_bundle_compiler.cc
  PUBLIC_DEPS kg::learn_ppf kg::cloud_io kg::graspdb kg::cds kg::models kg::bundle kg::geometry
  PRIVATE_DEPS kg::viz kg::grasp_hypotheses kg::grasp kg::demos_io kg::dynamics kg::common
               nlohmann_json::nlohmann_json CGAL::CGAL)
