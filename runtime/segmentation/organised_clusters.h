#pragma once
// Euclidean clusters of chosen pixels of an organised cloud, found in image
// space. Each chosen pixel is linked to the first valid pixel in four
// forward directions (right, down-left, down, down-right), skipping missing
// returns for up to max_gap pixels, when that pixel is chosen too and lies
// within the tolerance in 3-D; the clusters are the connected components
// (union-find). This is PCL's Euclidean clustering restricted to surface
// neighbours in the image: two surfaces join only through a chain of
// pixels, not across a strip of unchosen (table) pixels. About four
// distance tests per pixel instead of a search window per pixel.

#include <vector>

#include "runtime/geometry/point_cloud.h"

namespace kg {

struct OrganisedClusterOptions {
  float tolerance = 0.012f;  // metres between linked neighbours, at least
  // and at least noise_k x (noise_c0 + noise_c2 r^2), r the point's range
  // from the viewpoint: the difference of two noisy depths (the table's
  // measured noise, TableTopResult)
  float noise_k = 0, noise_c0 = 0, noise_c2 = 0;
  Eigen::Vector3f viewpoint = Eigen::Vector3f::Zero();
  int max_gap = 4;          // missing returns skipped along a direction, pixels
  int min_points = 80;      // smaller components are dropped
  int max_points = 300000;  // larger ones too
};

// Reusable buffers (never shrunk).
struct OrganisedClusterWorkspace {
  std::vector<int> parent;  // (pixels) union-find forest over the chosen pixels, -1: not chosen
  std::vector<int> root_cluster;  // (pixels) cluster of each root, -1: none yet
};

// Clusters of the pixels listed in `chosen` (cloud indices, valid points of
// an organised cloud), each sorted, in order of first appearance in `chosen`.
// Throws kg::ArgumentError for an unorganised cloud or an index out of range.
std::vector<std::vector<int>> OrganisedEuclideanClusters(const PointCloud& cloud,
                                                         const std::vector<int>& chosen,
                                                         const OrganisedClusterOptions& options,
                                                         OrganisedClusterWorkspace& ws);

}  // namespace kg
