# The MuJoCo world built from a scene: table, objects from their convex
# pieces, the KUKA LWR 4 under joint position control with gravity
# compensation, the WSG 50 with two force-limited slide fingers; the
# simulated Arm and Gripper; kinematic grasp trials.
kg_add_library(NAME sim_physics
  SOURCES sim_world_options.cc world_mjcf.cc sim_world.cc sim_arm.cc sim_gripper.cc grasp_trial.cc
  PUBLIC_DEPS kg::arm kg::grasp kg::sim_scene kg::hardware kg::geometry
  PRIVATE_DEPS kg::common mujoco::mujoco)
