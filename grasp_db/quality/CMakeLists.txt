# Grasp quality: contacts by closing the fingers, the antipodal test, the robust score.
kg_add_library(NAME grasp_quality
  SOURCES antipodal_test.cc grasp_quality.cc
  PUBLIC_DEPS kg::grasp_hypotheses)
