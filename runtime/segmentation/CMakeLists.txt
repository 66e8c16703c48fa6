# Table-top segmentation: RANSAC plane, points above it, Euclidean clusters
# (PCL, included only in table_top_segmenter.cc).
kg_add_library(NAME segmentation
  SOURCES table_top_segmenter.cc
  PUBLIC_DEPS kg::geometry Eigen3::Eigen
  PRIVATE_DEPS kg_pcl)
