kg_add_test(ray_caster_test.cc DEPS kg::raycast kg::sim_scene)
