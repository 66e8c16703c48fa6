kg_add_test(grasp_pipeline_test.cc DEPS kg::bench_experiment kg::sim_episode kg::sim_camera kg::bundle_compiler kg::models
            kg_test_allocation_counter TIMEOUT 240)
kg_add_test(fault_rates_test.cc DEPS kg::sim_episode)
kg_add_test(fault_injection_test.cc DEPS kg::bench_experiment kg::sim_episode kg::bundle_compiler kg::models TIMEOUT 240)
