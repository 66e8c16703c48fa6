#pragma once
// PCL's PPF registration (pcl::PPFEstimation + PPFHashMapSearch +
// PPFRegistration, the Drost et al. method as PCL implements it). PCL
// headers stay in the .cc.

#include <cstdint>
#include <memory>

#include "bench/ppf/pose_estimator.h"

namespace kg {

struct PclPpfOptions {
  // Model surflets PCL trains on: ours thinned to one per voxel of this
  // size, x diameter. Coarser than our 0.05 because PCL's feature hash
  // (h1 ^ h2 << 1 ^ h3 << 2 ^ h4 << 3 of small bin numbers) puts every
  // pair into a few hundred buckets: training and lookups grow with the
  // square of the pairs (the 954-surflet mug did not train in 9 minutes).
  double sampling_step_rel = 0.1;
  double angle_step =
      12.0 * 3.14159265358979 / 180.0;   // radians, PPFHashMapSearch angle discretisation
  double distance_step_rel = 0.05;       // x diameter, PPFHashMapSearch distance discretisation
  int reference_sampling_rate = 20;      // every 20th scene point is a reference (5%)
  double cluster_translation_rel = 0.1;  // x diameter
  double cluster_rotation = 15.0 * 3.14159265358979 / 180.0;  // radians
};

class PclPpfBaseline : public PoseEstimator {
 public:
  // Trains on the model's surflets (object frame), thinned to
  // options.sampling_step_rel.
  PclPpfBaseline(const PpfModel& model, const PclPpfOptions& options = {});
  ~PclPpfBaseline() override;
  std::string name() const override { return "pcl_ppf_registration"; }
  // Ordered model pairs in PCL's hash map: n (n - 1) for the n surflets it trained on.
  std::int64_t stored_pairs() const;
  PoseEstimate Estimate(const SceneSurflets& scene) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace kg
