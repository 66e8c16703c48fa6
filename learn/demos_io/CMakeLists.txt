# Demonstration files: the CSV reader/writer, the smoothing differentiator,
# the clean-up of raw recordings, the per-demo subsampling for training and
# the frames demos are learned in.
kg_add_library(NAME demos_io
  SOURCES demo_set.cc demo_csv.cc differentiate.cc demo_clean.cc demo_subsample.cc demo_frames.cc
  PUBLIC_DEPS kg::common Eigen3::Eigen)
