# Simulated grasping episodes and the success-rate experiment: the pipeline
# run against the MuJoCo world and the simulated Xtion, with ground truth,
# pushes, Wilson intervals and per-stage timings, and its picture.
kg_add_library(NAME sim_episode
  SOURCES sim_clock.cc sim_episode.cc wilson_interval.cc experiment.cc experiment_figure.cc
  PUBLIC_DEPS kg::pipeline kg::physics kg::camera kg::scene
  PRIVATE_DEPS kg::arm kg::common kg::viz mujoco::mujoco nlohmann_json::nlohmann_json)
