# `kgrasp bench ppf`: benchmark objects (shipped kitchenware plus an
# asymmetric L-block), camera scenes, pose errors, the OpenCV surface_matching
# and PCL PPFRegistration baselines, and the benchmark runner. Bench-only:
# nothing in runtime/ depends on it.
kg_add_library(NAME ppf_bench
  SOURCES bench_objects.cc pose_error.cc bench_scene.cc opencv_ppf_baseline.cc pcl_ppf_baseline.cc
          ppf_benchmark.cc
  PUBLIC_DEPS kg::ppf kg::learn_ppf kg::segmentation kg::geometry kg::hardware nlohmann_json::nlohmann_json
  PRIVATE_DEPS kg::models kg::camera kg::scene kg::viz kg_opencv_ppf kg_pcl)
