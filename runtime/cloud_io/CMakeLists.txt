# PCD and PLY point cloud files, read and written by the project's own
# parsers: no PCL io, so nothing of VTK reaches the lean runtime.
kg_add_library(NAME cloud_io
  SOURCES point_cloud_file.cc pcd_format.cc ply_format.cc lzf.cc cloud_text.cc scalar_type.cc
  PUBLIC_DEPS kg::geometry
  PRIVATE_DEPS kg::common)
