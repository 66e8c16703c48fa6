# PCD and PLY point cloud files through PCL's io (PCL headers stay in
# point_cloud_file.cc).
kg_add_library(NAME cloud_io
  SOURCES point_cloud_file.cc
  PUBLIC_DEPS kg::geometry
  PRIVATE_DEPS kg_pcl_io)
