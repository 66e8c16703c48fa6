# Offline learning (SEDS, CDS): one library per subfolder.
kg_add_subdirectories()
