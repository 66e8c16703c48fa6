kg_add_test(voxel_convex_pieces_test.cc DEPS kg::bundle_compiler kg::models)
kg_add_test(grasp_pipeline_test.cc DEPS kg::sim_episode kg::bundle_compiler kg::models TIMEOUT 240)
kg_add_test(cds_reach_generator_test.cc DEPS kg::pipeline kg::cds)
kg_add_test(experiment_figure_test.cc DEPS kg::sim_episode)
