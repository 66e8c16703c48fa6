#pragma once
// Scene surflets as float structure-of-arrays (the layout the matcher's
// batch feature loop reads), and their preparation from a point cloud:
// voxel subsampling (one point per voxel of a given step, coarser when a
// size budget demands, finer when too few points would be left), then normals by PCA over the full
// resolution neighbourhood (pixel window for organised clouds, k-d tree
// radius otherwise), oriented towards the sensor.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "runtime/geometry/point_cloud.h"
#include "runtime/ppf/kd_tree.h"

namespace kg {

struct SceneSurflets {
  std::vector<float> x, y, z;     // (N) metres, frame of the source cloud
  std::vector<float> nx, ny, nz;  // (N) unit normals, oriented towards the viewpoint

  int size() const { return static_cast<int>(x.size()); }
  bool empty() const { return x.empty(); }
  void clear();
  void push_back(const Eigen::Vector3f& p, const Eigen::Vector3f& n);
  Eigen::Vector3f point(int i) const { return {x[i], y[i], z[i]}; }
  Eigen::Vector3f normal(int i) const { return {nx[i], ny[i], nz[i]}; }
};

struct ScenePrepOptions {
  double sampling_step = 0;      // metres: voxel size of the subsampling (0: only the budget below)
  int max_points = 5000;         // |S| budget: a coarser voxel size when the step leaves more
  int min_points = 0;            // and a finer one when sampling_step leaves fewer (all points
                                 // when the input has no more): a small or distant cluster keeps
                                 // more evidence for the votes under noise (0: off; off by
                                 // default: 2500 raised wrong models' scores on real clouds
                                 // above the verification threshold calibrated without it)
  double normal_radius = 0.016;  // metres: PCA neighbourhood radius, at least (8 mm held to 1x
                                 // Xtion noise only, see README)
  double normal_radius_rel = 3.0;  // and at least this x the sampling step (the larger of
                                   // sampling_step and the budget's voxel step)
  int organised_window = 3;       // PCA over about (2w + 1)^2 points: organised clouds take a pixel
                                  // window spanning the radius, sampled every few pixels; radius
                                  // queries on other clouds are thinned to that many
  int min_normal_neighbours = 5;  // fewer neighbours: the point is dropped
  Eigen::Vector3f viewpoint = Eigen::Vector3f::Zero();  // sensor origin in the cloud frame, metres
  bool IsValid(std::string* error) const;
};

// What preparation did.
struct ScenePrepSummary {
  int input_points = 0;   // valid (finite) points considered
  int kept_points = 0;    // |S|
  double voxel_step = 0;  // metres, 0 when every valid point was kept
  bool used_cloud_normals = false;
  double normal_radius = 0;  // metres, the PCA radius used
};

// Reusable buffers of PrepareSceneSurflets (never shrunk).
struct ScenePrepWorkspace {
  std::vector<int> valid;                 // indices of the points considered
  std::vector<std::uint64_t> voxel_keys;  // (voxel key << 32 | position) per valid point
  std::vector<int> kept;                  // indices of the subsampled points
  std::vector<int> neighbours;            // scratch for radius queries
  Eigen::Matrix3Xf valid_points;          // (3 x V) for the k-d tree
  KdTree3f tree;
};

// Fills `out` from the points of `cloud` listed in `indices` (all points
// when null). Non-finite points are skipped. Uses the cloud's normals when
// it has them (re-oriented towards the viewpoint). Throws kg::ArgumentError
// for invalid options or out-of-range indices.
ScenePrepSummary PrepareSceneSurflets(const PointCloud& cloud, const std::vector<int>* indices,
                                      const ScenePrepOptions& options, ScenePrepWorkspace& ws,
                                      SceneSurflets* out);

}  // namespace kg
