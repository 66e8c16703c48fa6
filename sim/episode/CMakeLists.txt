# Simulated grasping episodes: the runtime pipeline run against the MuJoCo
# world and the simulated Xtion, with ground truth and pushes.
kg_add_library(NAME sim_episode
  SOURCES sim_clock.cc sim_episode.cc
  PUBLIC_DEPS kg::pipeline kg::sim_physics kg::sim_camera kg::sim_scene
  PRIVATE_DEPS kg::arm kg::common mujoco::mujoco)
