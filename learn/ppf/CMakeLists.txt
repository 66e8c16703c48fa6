# Offline PPF model building: surflet sampling, pair tables with the paper's
# symmetry pruning, and the bundle writer for the "ppf" section.
kg_add_library(NAME learn_ppf
  SOURCES surflet_sampling.cc ppf_model_builder.cc ppf_model_writer.cc
  PUBLIC_DEPS kg::ppf kg::geometry kg::bundle)
