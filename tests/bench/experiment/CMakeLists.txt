kg_add_test(experiment_figure_test.cc DEPS kg::bench_experiment)
