# The grasping pipeline: the model library (bundles only), grasp selection,
# and the episode state machine over the hardware interfaces.
kg_add_library(NAME pipeline
  SOURCES object_model.cc model_library.cc grasp_selector.cc
  PUBLIC_DEPS kg::ppf kg::grasp kg::arm kg::hardware kg::bundle kg::geometry
  PRIVATE_DEPS kg::common)
