# Grasp database building (BADGr, hypotheses, quality): one library per subfolder.
kg_add_subdirectories()
