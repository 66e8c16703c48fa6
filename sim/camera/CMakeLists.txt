# The simulated Asus Xtion PRO: Embree ray casting (runtime/raycast) and a
# structured-light depth noise model behind the kg::Camera interface.
kg_add_library(NAME sim_camera
  SOURCES depth_noise.cc gaussian_sampler.cc sim_camera.cc
  PUBLIC_DEPS kg::hardware kg::raycast kg::sim_scene kg::geometry
  PRIVATE_DEPS kg::common Threads::Threads)
