# Grasp hypotheses from BADGr boxes and their checks: the object's ray queries
# (Embree via runtime/raycast), FCL collision of the WSG 50 model, the
# one-fingertip shift rule.
kg_add_library(NAME grasp_hypotheses
  SOURCES object_ray_caster.cc gripper_collision_checker.cc finger_closing.cc grasp_hypothesis.cc
          hypothesis_check.cc
  PUBLIC_DEPS kg::grasp kg::geometry
  PRIVATE_DEPS kg::raycast fcl)
