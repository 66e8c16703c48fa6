# The LASA handwriting benchmark of the SEDS learner (read from
# ../shared/data/lasa, never copied): the runner, its JSON, report and picture.
kg_add_library(NAME bench_lasa
  SOURCES lasa_benchmark.cc
  PUBLIC_DEPS kg::seds kg::lpvds kg::demos_io kg::dynamics kg::viz nlohmann_json::nlohmann_json
  PRIVATE_DEPS kg::bench_stats kg::common Threads::Threads)
