# Perception of one point cloud as `kgrasp detect` runs it: the PPF models of
# a bundle folder, then units, table-top segmentation and PPF detection per
# cluster (the clusters on all cores).
kg_add_library(NAME perception
  SOURCES ppf_model_folder.cc cloud_detection.cc
  PUBLIC_DEPS kg::ppf kg::segmentation kg::geometry Eigen3::Eigen
  PRIVATE_DEPS kg::bundle kg::common Threads::Threads)
