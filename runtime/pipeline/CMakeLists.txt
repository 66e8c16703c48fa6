# The grasping pipeline over the hardware interfaces: the model library
# (bundles only), perception (segmentation + PPF detection), grasp
# selection, reach generators and the episode state machine.
kg_add_library(NAME pipeline
  SOURCES object_model.cc model_library.cc scene_perception.cc grasp_selector.cc line_reach.cc cds_reach_generator.cc reach_generator.cc
          episode_result.cc safety_monitor.cc grasp_pipeline.cc
  PUBLIC_DEPS kg::perception kg::ppf kg::dynamics kg::segmentation kg::grasp kg::arm kg::hardware kg::bundle kg::geometry
  PRIVATE_DEPS kg::common)
