# The simulated hardware measured and drawn: `kgrasp bench sim` (physics
# real-time factor, camera frame time, IK against KDL's LMA, FK and Jacobian
# times) and the camera frames of `kgrasp sim scene` (timing and picture).
kg_add_library(NAME bench_sim
  SOURCES sim_benchmark.cc scene_frames.cc
  PUBLIC_DEPS kg::sim_camera kg::sim_scene kg::geometry kg::viz nlohmann_json::nlohmann_json
  PRIVATE_DEPS kg::bench_stats kg::sim_physics kg::arm kg::grasp kg::models kg::common)
