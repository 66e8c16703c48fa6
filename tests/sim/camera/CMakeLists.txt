kg_add_test(gaussian_sampler_test.cc DEPS kg::sim_camera)
kg_add_test(sim_camera_test.cc DEPS kg::sim_camera kg::sim_scene)
