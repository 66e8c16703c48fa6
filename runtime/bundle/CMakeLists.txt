kg_add_library(NAME bundle
  SOURCES h5.cc bundle_seal.cc bundle_writer.cc bundle_reader.cc mesh_section.cc
  PUBLIC_DEPS kg::geometry kg::common
  PRIVATE_DEPS kg_hdf5)
