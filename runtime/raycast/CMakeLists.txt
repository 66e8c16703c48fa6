# Ray casting against triangle meshes placed at poses (Embree 3). Shared by
# the simulated camera (sim/camera) and the grasp database's finger closing
# (grasp_db/hypotheses); none of the runtime's online libraries link it.
kg_add_library(NAME raycast
  SOURCES ray_caster.cc
  PUBLIC_DEPS kg::geometry Eigen3::Eigen
  PRIVATE_DEPS kg::common embree)
