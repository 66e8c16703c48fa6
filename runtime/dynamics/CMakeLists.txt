# Learned dynamics at run time: GMM gating and GMR, SEDS evaluation, rollouts,
# stability verification, the CDS model and controller. Evaluation only: the
# fitting lives in learn/. Links neither NLopt nor Ceres.
kg_add_library(NAME dynamics
  SOURCES gaussian_mixture.cc gaussian_gating.cc seds_model.cc seds_ds.cc ds_rollout.cc
          stability_verification.cc cds_model.cc cds_controller.cc
  PUBLIC_DEPS kg::bundle Eigen3::Eigen)
