# PCD and PLY point cloud files, read and written by the project's own
# parsers: no PCL io, so nothing of VTK reaches the lean runtime; 16-bit depth
# PNGs (libpng) with pinhole intrinsics (JSON) back-projected into clouds.
kg_add_library(NAME cloud_io
  SOURCES point_cloud_file.cc pcd_format.cc ply_format.cc lzf.cc cloud_text.cc scalar_type.cc depth_image.cc
  PUBLIC_DEPS kg::geometry
  PRIVATE_DEPS kg::common kg_png nlohmann_json::nlohmann_json)
