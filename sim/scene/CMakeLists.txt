# Scenes: the description (scene.h), its JSON file, the table mesh, the camera
# placement, loading objects from bundles and the seeded random generator.
kg_add_library(NAME sim_scene
  SOURCES table_mesh.cc camera_placement.cc scene_io.cc scene_geometry.cc random_scene.cc
          object_ahead_scene.cc
  PUBLIC_DEPS kg::geometry
  PRIVATE_DEPS kg::common kg::bundle nlohmann_json::nlohmann_json)
