# Gaussian mixtures by EM (k-means++ seeding, log-domain responsibilities,
# BIC model selection).
kg_add_library(NAME gmm
  SOURCES gmm_em.cc
  PUBLIC_DEPS kg::dynamics Eigen3::Eigen)
