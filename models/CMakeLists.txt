# kg::models -- the shipped kitchenware (procedural surfaces of revolution,
# the mug's handle, convex pieces for physics) and mesh file import/export
# (assimp for reading OBJ/PLY/STL, own writers for OBJ/PLY/STL), and the
# preparation of users' meshes: unit, repair (repair/, CGAL), object frame.
kg_add_library(NAME models
  SOURCES
    profile_curve.cc
    revolution_mesh.cc
    handle_tube.cc
    convex_hull.cc
    convex_pieces.cc
    piece_coverage.cc
    kitchenware.cc
    kitchenware_variants.cc
    mesh_import.cc
    mesh_size_check.cc
    mesh_export.cc
    object_frame.cc
    mesh_preparation.cc
  PUBLIC_DEPS kg::mesh_repair kg::geometry kg::common Eigen3::Eigen
  PRIVATE_DEPS assimp::assimp nlohmann_json::nlohmann_json)
add_subdirectory(repair)
