# CDS learning (Shukla & Billard 2012): split reach demos into approach and
# tangent coordinates, fit master and slave by SEDS and the inference mixture
# by constrained EM; and the synthetic reach-demo generator.
kg_add_library(NAME cds
  SOURCES reach_demo_generator.cc cds_learner.cc
  PUBLIC_DEPS kg::seds kg::gmm kg::demos_io kg::dynamics Eigen3::Eigen)
