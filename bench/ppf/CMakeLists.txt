# `kgrasp bench ppf`: benchmark objects (shipped kitchenware plus an
# asymmetric L-block), camera scenes, pose errors, the OpenCV surface_matching
# and PCL PPFRegistration baselines, and the benchmark runner.
kg_add_library(NAME bench_ppf
  SOURCES bench_objects.cc pose_error.cc bench_scene.cc opencv_ppf_baseline.cc pcl_ppf_baseline.cc
          ppf_benchmark.cc open_set.cc
  PUBLIC_DEPS kg::perception kg::ppf kg::learn_ppf kg::segmentation kg::geometry kg::hardware nlohmann_json::nlohmann_json
  PRIVATE_DEPS kg::bench_stats kg::common kg::models kg::sim_camera kg::sim_scene kg::viz kg_opencv_ppf kg_pcl_io)
