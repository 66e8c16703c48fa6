# The simulated Asus Xtion PRO: an Embree ray caster and a structured-light
# depth noise model behind the kg::Camera interface.
kg_add_library(NAME camera
  SOURCES ray_caster.cc depth_noise.cc gaussian_sampler.cc sim_camera.cc
  PUBLIC_DEPS kg::hardware kg::scene
  PRIVATE_DEPS embree Threads::Threads)
