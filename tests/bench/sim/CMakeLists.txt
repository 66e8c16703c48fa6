kg_add_test(sim_benchmark_test.cc DEPS kg::bench_sim kg::common)
kg_add_test(scene_frames_test.cc DEPS kg::bench_sim kg::sim_camera kg::sim_scene kg::models kg::common)
