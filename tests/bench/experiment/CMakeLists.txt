kg_add_test(experiment_figure_test.cc DEPS kg::bench_experiment)
kg_add_test(wilson_interval_test.cc DEPS kg::bench_experiment)
kg_add_test(episode_figures_test.cc DEPS kg::bench_experiment kg::sim_scene)
kg_add_test(distractor_set_test.cc DEPS kg::bench_experiment kg::models)
