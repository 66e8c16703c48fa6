kg_add_subdirectories()
