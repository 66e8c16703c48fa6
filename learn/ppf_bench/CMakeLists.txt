# `kgrasp bench ppf`: benchmark objects (shipped kitchenware plus an
# asymmetric L-block), camera scenes, pose errors, the OpenCV surface_matching
# and PCL PPFRegistration baselines, and the benchmark runner. Bench-only:
# nothing in runtime/ depends on it.
kg_add_library(NAME ppf_bench
  SOURCES bench_objects.cc pose_error.cc bench_scene.cc
  PUBLIC_DEPS kg::ppf kg::learn_ppf kg::segmentation kg::geometry
  PRIVATE_DEPS kg::models kg::camera kg::scene)
