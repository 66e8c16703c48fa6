# Perception of one point cloud as `kgrasp detect` and the pipeline run it:
# the PPF models of a bundle folder, the sensor cloud from a file, units,
# table-top segmentation, PPF detection per cluster (the clusters on all
# cores), and the decision per cluster (upright prior, snapping, scene-fit
# verification, "unknown").
kg_add_library(NAME perception
  SOURCES ppf_model_folder.cc scene_fit.cc cluster_interpretation.cc
          cloud_detection.cc sensor_cloud.cc
  PUBLIC_DEPS kg::ppf kg::segmentation kg::geometry Eigen3::Eigen
  PRIVATE_DEPS kg::bundle kg::cloud_io kg::common kg_pcl Threads::Threads)
