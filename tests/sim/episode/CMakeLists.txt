kg_add_test(grasp_pipeline_test.cc DEPS kg::bench_experiment kg::sim_episode kg::sim_camera kg::bundle_compiler kg::models
            kg_test_allocation_counter TIMEOUT 240)
