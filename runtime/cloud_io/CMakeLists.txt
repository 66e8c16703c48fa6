#PCD and PLY point cloud files through PCL's io (the only PCL user in the
#runtime's io path; PCL headers stay in point_cloud_file.cc).
kg_add_library(
    NAME cloud_io SOURCES point_cloud_file.cc PUBLIC_DEPS kg::geometry PRIVATE_DEPS kg_pcl)
