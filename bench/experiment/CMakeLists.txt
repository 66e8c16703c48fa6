# The success-rate experiment: simulated episodes over seeded random scenes,
# Wilson intervals, per-stage timings, its JSON and its picture.
kg_add_library(NAME bench_experiment
  SOURCES wilson_interval.cc experiment.cc experiment_figure.cc
  PUBLIC_DEPS kg::sim_episode kg::sim_scene kg::pipeline
  PRIVATE_DEPS kg::arm kg::common kg::viz nlohmann_json::nlohmann_json)
