#pragma once
// OpenCV's surface_matching detector (cv::ppf_match_3d::PPF3DDetector, the
// Drost et al. method as OpenCV implements it), optionally followed by its
// ICP as the module's own sample does. OpenCV headers stay in the .cc.

#include <cstdint>
#include <memory>

#include "bench/ppf/pose_estimator.h"

namespace kg {

struct OpenCvPpfOptions {
  // Model sampling (relativeSamplingStep: a grid of 1 / step cells along each
  // bounding-box side). 0.1, not our 0.05: OpenCV's hash table keeps one
  // linked list per key and walks it on every insert and vote, so training
  // and matching grow with the square of the pairs per key (0.05 takes
  // minutes per object, 0.1 about a second).
  double sampling_step_rel = 0.1;
  double distance_step_rel = 0.05;   // feature distance step, x diameter
  int num_angles = 30;               // angle discretisation
  double reference_fraction = 0.05;  // relativeSceneSampleStep
  double scene_distance_rel = 0.04;  // scene subsampling, x diameter (relativeSceneDistance)
  int icp_poses = 2;  // best matches refined by OpenCV's ICP; the lowest residual wins
  // OpenCV's ICP iterations (0: match() alone, the best match is the answer).
  // Off by default: on the bench scenes ICP(50, 0.005, 2.5, 8 levels) took
  // ~130 ms per scene and lowered recognition (0 of 7 scenes vs 1 of 7).
  int icp_iterations = 0;
};

class OpenCvPpfBaseline : public PoseEstimator {
 public:
  // Trains on the model's dense surflets (object frame).
  OpenCvPpfBaseline(const PpfModel& model, const OpenCvPpfOptions& options = {});
  ~OpenCvPpfBaseline() override;
  std::string name() const override { return "opencv_surface_matching"; }
  // Ordered model pairs OpenCV's hash table holds: n (n - 1) for the n
  // points its own sampling (samplePCByQuantization) keeps of the model.
  std::int64_t stored_pairs() const;
  PoseEstimate Estimate(const SceneSurflets& scene) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace kg
