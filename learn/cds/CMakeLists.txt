# CDS learning (Shukla & Billard 2012): split reach demos into approach and
# tangent coordinates, fit master and slave by SEDS and the inference mixture
# by constrained EM; the synthetic reach-demo generator; pictures.
kg_add_library(NAME cds
  SOURCES reach_demo_generator.cc cds_learner.cc cds_plot.cc
  PUBLIC_DEPS kg::seds kg::lpvds kg::gmm kg::demos_io kg::dynamics kg::viz Eigen3::Eigen)
