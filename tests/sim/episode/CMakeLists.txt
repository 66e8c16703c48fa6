kg_add_test(grasp_pipeline_test.cc DEPS kg::bench_experiment kg::sim_episode kg::bundle_compiler kg::models TIMEOUT 240)
