# `kgrasp bench graspdb`: the grasp database of every shipped object, timed
# (median of repeated builds), against the build-time and checks/s goals.
kg_add_library(NAME bench_graspdb
  SOURCES graspdb_benchmark.cc
  PUBLIC_DEPS kg::graspdb kg::viz nlohmann_json::nlohmann_json
  PRIVATE_DEPS kg::models kg::grasp kg::common)
