#pragma once
// The interface every method of `kgrasp bench ppf` implements: train once
// on a model, then estimate object poses in prepared scene surflets. The
// benchmark times Estimate() in process CPU time, so methods that use
// several threads internally are charged for all of them.

#include <string>
#include <vector>

#include "runtime/geometry/pose.h"
#include "runtime/ppf/ppf_model.h"
#include "runtime/ppf/scene_surflets.h"

namespace kg {

// Estimated poses, best first, plus the stage times a method reports.
struct PoseEstimate {
  std::vector<Pose> X_SO;  // object poses in the scene frame, best first (may be empty)
  double vote_ms = 0;      // stage times in CPU milliseconds where the method reports them
  double cluster_ms = 0;
  double refine_ms = 0;
};

class PoseEstimator {
 public:
  virtual ~PoseEstimator() = default;
  virtual std::string name() const = 0;
  // Estimates in `scene` (surflets in the camera frame, normals towards the camera).
  virtual PoseEstimate Estimate(const SceneSurflets& scene) = 0;
};

}  // namespace kg
