kg_add_test(gaussian_sampler_test.cc DEPS kg::camera)
kg_add_test(ray_caster_test.cc DEPS kg::camera kg::scene)
kg_add_test(sim_camera_test.cc DEPS kg::camera kg::scene)
kg_add_test(sim_scene_cli_test.cc DEPS kg::bundle kg::cloud_io kg::scene)
