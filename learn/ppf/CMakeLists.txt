# Offline PPF model building: surflet sampling and pair tables with the
# paper's symmetry pruning (the /ppf section's reader and writer are
# runtime/ppf/ppf_model_io.h).
kg_add_library(NAME learn_ppf
  SOURCES surflet_sampling.cc ppf_model_builder.cc
  PUBLIC_DEPS kg::ppf kg::geometry kg::bundle)
