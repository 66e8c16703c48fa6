# Simulated grasping episodes: the runtime pipeline run against the MuJoCo
# world and the simulated Xtion, with ground truth, pushes and injected
# hardware faults.
kg_add_library(NAME sim_episode
  SOURCES sim_clock.cc live_camera.cc fault_kind.cc fault_rates.cc fault_injector.cc sim_episode_rig.cc sim_episode.cc
  PUBLIC_DEPS kg::pipeline kg::sim_physics kg::sim_camera kg::sim_scene
  PRIVATE_DEPS kg::arm kg::common mujoco::mujoco)
