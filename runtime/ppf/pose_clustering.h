#pragma once
// Pose hypotheses from the vote and their clustering (Drost et al.: greedy,
// in order of decreasing votes; a cluster's score is the sum of its votes).
// For objects symmetric about z the yaw about the object axis is collapsed
// first, so poses that differ only by that yaw fall into the same cluster.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "runtime/geometry/pose.h"
#include "runtime/geometry/symmetry.h"

namespace kg {

// One peak of one reference point's accumulator.
struct PoseHypothesis {
  Pose X_SO;         // object pose in the scene frame S
  double votes = 0;  // accumulator value of the peak
};

struct PoseClusteringOptions {
  double max_translation =
      0.0;  // metres between a pose and the cluster seed (Detector: 0.1 x diameter)
  double max_rotation =
      0.26;              // radians between rotations (for symmetric objects: between the z axes)
  int max_clusters = 8;  // clusters returned, best first
  bool IsValid(std::string* error) const;
};

struct PoseCluster {
  Pose X_SO;         // vote-weighted mean pose of the members (yaw-collapsed when symmetric)
  double votes = 0;  // sum of the members' votes
  int size = 0;      // number of members
};

// The same pose with its yaw about the object z axis replaced by a canonical
// one: R_SO' has the same z column as R_SO and its x column as close as
// possible to `hint_S` (FrameFromZ). Translation unchanged.
Pose CollapseYaw(const Pose& X_SO, const Eigen::Vector3d& hint_S = Eigen::Vector3d::UnitX());

// Clusters `hypotheses` (reordered in place by decreasing votes; collapsed
// in place when symmetric). `out` is cleared and filled, best first.
void ClusterPoses(std::vector<PoseHypothesis>& hypotheses, Symmetry symmetry,
                  const PoseClusteringOptions& options, std::vector<PoseCluster>* out);

}  // namespace kg
