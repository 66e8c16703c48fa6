# SEDS learning: the stable parametrisation, MSE and likelihood objectives
# with analytic gradients, the learner (EM init + NLopt L-BFGS), accuracy
# metrics, the evaluation against the kernel-regression floor, and model
# pictures (2-D streamlines, 3-D projections).
kg_add_library(NAME seds
  SOURCES seds_parameters.cc seds_objective.cc seds_learner.cc ds_metrics.cc seds_plot.cc
          ds_cross_validation.cc
          ds_evaluation.cc ds_projection_plot.cc
  PUBLIC_DEPS kg::demos_io kg::gmm kg::dynamics kg::viz Eigen3::Eigen Threads::Threads
  PRIVATE_DEPS kg::common NLopt::nlopt)
