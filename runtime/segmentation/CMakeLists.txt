#Table - top segmentation : RANSAC plane, points above it, Euclidean clusters
#(image - space on organised clouds; PCL, included only in
#table_top_segmenter.cc, otherwise).
kg_add_library(NAME segmentation SOURCES table_top_segmenter.cc organised_clusters.cc PUBLIC_DEPS
                   kg::geometry Eigen3::Eigen PRIVATE_DEPS kg_pcl)
