# The runtime: one library per subfolder. It links neither NLopt nor Ceres.
kg_add_subdirectories()
