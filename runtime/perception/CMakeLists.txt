# Perception of one point cloud as `kgrasp detect` runs it: the PPF models of
# a bundle folder, then units, table-top segmentation and PPF detection per
# cluster (the clusters on all cores).
kg_add_library(NAME perception
  SOURCES ppf_model_folder.cc scene_fit.cc cluster_interpretation.cc
          cloud_detection.cc sensor_cloud.cc
  PUBLIC_DEPS kg::ppf kg::segmentation kg::geometry Eigen3::Eigen
  PRIVATE_DEPS kg::bundle kg::cloud_io kg::common kg_pcl Threads::Threads)
