# The success-rate experiment: simulated episodes over seeded random scenes,
# Wilson intervals, per-stage timings, its JSON and its picture; the pictures
# of one episode (`kgrasp run --png`).
kg_add_library(NAME bench_experiment
  SOURCES wilson_interval.cc experiment.cc experiment_figure.cc episode_figures.cc
          distractor_set.cc distractor_figure.cc
  PUBLIC_DEPS kg::sim_episode kg::sim_scene kg::pipeline kg::viz
  PRIVATE_DEPS kg::models kg::bench_stats kg::sim_camera kg::arm kg::common nlohmann_json::nlohmann_json)
