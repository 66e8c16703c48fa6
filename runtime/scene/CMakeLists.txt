# Scenes: the description (scene.h), its JSON file, the table mesh, the camera
# placement, loading objects from bundles and the seeded random generator.
kg_add_library(NAME scene
  SOURCES table_mesh.cc camera_placement.cc
  PUBLIC_DEPS kg::geometry)
