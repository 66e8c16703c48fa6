#pragma once
// Table-top segmentation (the paper's ROS service, with PCL inside the .cc):
// RANSAC fit of the dominant plane, the points above it (above the table's
// measured depth noise), their Euclidean clusters, and fragments (handles)
// merged back into the object they belong to. Organised clouds with NaN for missing returns are
// fine. A cloud without a table (a single object, a cluster cut out by hand) is reported as such
// (kNoPlane), so the caller can treat the whole cloud as one cluster.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "runtime/geometry/point_cloud.h"

namespace kg {

struct TableTopOptions {
  double plane_distance = 0.012;     // metres: RANSAC inlier band around the plane
  int plane_iterations = 300;        // RANSAC iterations
  int ransac_points = 20000;         // RANSAC runs on at most this many points (evenly strided)
  double min_plane_fraction = 0.15;  // a table holds at least this fraction of the valid points
  double min_plane_size = 0.2;       // metres: and spans at least this along both in-plane axes
  double min_height = 0.006;         // metres above the plane where objects begin, at least
  double noise_sigmas = 2.0;  // and at least this x the table's depth noise at the point's range
                              // (measured on the frame: the points below the plane)
  double max_height = 0.6;    // metres above the plane where they end
  double cluster_tolerance = 0.012;  // metres: Euclidean clustering distance (organised clouds:
                                     // at least 3 sigma of two neighbours' depth difference)
  int min_cluster_points = 80;
  int max_cluster_points = 300000;
  // Fragments: a cluster whose lowest point is more than support_gap above
  // the height where objects begin does not stand on the table. It joins
  // the nearest standing cluster within fragment_distance (a mug's handle
  // seen apart from the body, a wine glass's bowl apart from its stem); one
  // that joins none with fewer than blob_points points is a stray blob and
  // is dropped.
  double support_gap = 0.015;       // metres
  double fragment_distance = 0.03;  // metres, closest points
  int blob_points = 300;
  Eigen::Vector3f viewpoint =
      Eigen::Vector3f::Zero();  // sensor origin in the cloud frame: "above" faces it
  bool IsValid(std::string* error) const;
};

enum class TableTopStatus {
  kOk,          // a plane and at least one cluster above it
  kEmptyScene,  // a plane but nothing on it (or no valid points at all)
  kNoPlane,     // no plane large enough to be a table
};
// "ok", "empty scene", "no plane".
const char* ToString(TableTopStatus status);

struct TableTopResult {
  TableTopStatus status = TableTopStatus::kEmptyScene;
  Eigen::Vector3f normal =
      Eigen::Vector3f::Zero();  // unit plane normal towards the viewpoint (table "up"), cloud frame
  float offset = 0;             // plane: normal . p + offset = 0, metres
  int valid_points = 0;         // finite points in the cloud
  int plane_inliers = 0;        // points within plane_distance of the plane
  float noise_c0 = 0, noise_c2 = 0;  // the table's measured depth noise: sigma(r) = c0 + c2 r^2
                                     // metres, r the range from the viewpoint
  std::vector<std::vector<int>> clusters;  // indices into the cloud, largest cluster first
  double plane_ms = 0, cluster_ms = 0;     // wall-clock milliseconds
};

// The segmenter with its reusable buffers: a camera loop keeps one and calls
// Segment() per frame; the buffers grow to the largest cloud seen and are
// not freed between frames. The plane is found and refined on an evenly
// strided subset (at most ransac_points); one pass over every valid point
// then counts the plane's inliers and picks the points above it.
class TableTopSegmenter {
 public:
  // Throws kg::ArgumentError for invalid options.
  explicit TableTopSegmenter(const TableTopOptions& options = {});
  ~TableTopSegmenter();
  TableTopSegmenter(TableTopSegmenter&&) noexcept;
  TableTopSegmenter& operator=(TableTopSegmenter&&) noexcept;

  // Throws kg::ArgumentError for an organised cloud whose size is not
  // width x height.
  TableTopResult Segment(const PointCloud& cloud);
  // Sizes and touches the per-point buffers for clouds of up to `points`
  // points, so that the first frame does not pay for allocating them and
  // faulting their pages in (about 20 ms for 640 x 480 on the 2-core VM).
  // A camera loop calls it once at startup; later calls with no more points
  // do nothing.
  void Reserve(int points);
  const TableTopOptions& options() const { return options_; }

 private:
  struct Buffers;  // PCL clouds and index lists (table_top_segmenter.cc)
  TableTopOptions options_;
  std::unique_ptr<Buffers> buffers_;
};

// One-off segmentation (a TableTopSegmenter used once). Throws as above.
TableTopResult SegmentTableTop(const PointCloud& cloud, const TableTopOptions& options = {});

// The points of `cloud` listed in `indices`, as an unorganised cloud (with
// normals when the cloud has them).
PointCloud ExtractPoints(const PointCloud& cloud, const std::vector<int>& indices);

}  // namespace kg
