kg_add_test(cds_reach_generator_test.cc DEPS kg::pipeline kg::cds)
kg_add_test(safety_monitor_test.cc DEPS kg::pipeline kg::arm)
