# PPF pose detection (Drost et al. 2010 with the paper's symmetry extension):
# model value type and bundle reader, hash table, matcher, clustering, ICP.
kg_add_library(NAME ppf
  SOURCES ppf_feature.cc ppf_hash_table.cc ppf_model.cc ppf_model_io.cc kd_tree.cc scene_surflets.cc
          ppf_matcher.cc pose_clustering.cc point_to_plane_icp.cc detector.cc
  PUBLIC_DEPS kg::geometry kg::bundle Eigen3::Eigen
  PRIVATE_DEPS kg::common)
# The batch feature loop vectorises only when sqrt need not set errno and
# floating-point operations may be executed speculatively (neither changes
# any result).
target_compile_options(kg_ppf PRIVATE -fno-math-errno -fno-trapping-math)
