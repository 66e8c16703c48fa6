#pragma once
// Hypothesis verification: how well one object model at one pose explains
// one cluster of a depth sensor's cloud, in figures that mean the same for
// every model, so that models compete on them and a cluster that no model
// explains is "unknown".
//
//   support     of the model surface the sensor would see from the viewpoint
//               at this pose (a point-based z-buffer of the model's dense
//               surflets, facing the viewpoint), the fraction that a cluster
//               point confirms within `tolerance` along the line of sight;
//               model surface where the sensor saw through it (observed depth
//               behind it: a free-space violation) or where the cluster lies in
//               front of it counts against; surface hidden behind other points,
//               explained by points of another cluster (an object split in two)
//               or without any return does not count
//   violation   the free-space violations' share of that surface, plus the
//               model's surface sunk below the table plane
//   explained   the fraction of the cluster's points within `tolerance` of
//               the model surface
//   size gate   with a table: the model's top above the table against the
//               cluster's, both ways (a model too tall or too short fails);
//               the cluster not reaching below the model's bottom by more
//               than height_tolerance (a model floating over the cluster's
//               foot); and no more than a trace of the model sunk into the
//               table (a rigid object rests on it: a can upside down in a
//               wider jar's cluster reaches through the table top)
//   extent gate the cluster's extent across the line of sight, on both axes
//               of the image (across the table and up it), against the
//               model's silhouette at this pose: a cluster wider than the
//               silhouette (a jar 40 % wider than the can) is not that model
//               at any pose; a narrower one may be occluded and is left to
//               support
//   score       support x explained (0 when a gate fails)
//
// The line-of-sight image is a local pinhole projection about the direction
// from the viewpoint to the cluster, with bins of about two of the cluster's
// point spacings (at least 1.5 model surflet steps): it needs neither the
// sensor's intrinsics nor an organised cloud.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "runtime/geometry/point_cloud.h"
#include "runtime/geometry/pose.h"
#include "runtime/ppf/ppf_model.h"

namespace kg {

struct SceneFitOptions {
  double tolerance = 0.006;  // metres: a cluster point this close confirms model surface
  double depth_tolerance_factor =
      2.0;  // x tolerance: observed depth this far behind model surface is a violation
  int max_model_points = 2500;        // model surflets tested (evenly strided)
  int max_cluster_points = 600;       // cluster points tested for `explained` (evenly strided)
  double height_tolerance = 0.015;    // metres: size gate, |model top - cluster top| allowed ...
  double height_tolerance_rel = 0.2;  // ... or this fraction of the model's height, the larger
  double max_sink = 0.008;            // metres: model surface this far below the table is sunk
  double max_sunk_fraction = 0.01;    // more sunk model surface fails the size gate
  int min_observed = 30;              // model points with a verdict needed for any score
  // Extent gate: the cluster's extent (1st to 99th percentile) on an image
  // axis may exceed the model silhouette's by this much (metres, sensor
  // noise and edge pixels) ...
  double extent_tolerance = 0.01;
  double extent_tolerance_rel = 0.1;  // ... plus this fraction of the silhouette's extent
  bool IsValid(std::string* error) const;
};

struct SceneFit {
  double support = 0;
  double violation = 0;
  double explained = 0;
  double score = 0;                       // support x explained, 0 when !size_ok or !extent_ok
  bool size_ok = true;                    // the height and sink tests of the size gate
  double sunk = 0;                        // share of the model's surface sunk into the table
  double model_top = 0, cluster_top = 0;  // metres above the table (0 without one)
  double model_bottom = 0, cluster_bottom = 0;  // metres above the table (0 without one)
  bool extent_ok = true;
  // Metres at the cluster's depth, across the line of sight: (across the
  // table, up the table; without a table two perpendicular image axes).
  Eigen::Vector2d model_extent = Eigen::Vector2d::Zero();    // the silhouette at this pose
  Eigen::Vector2d cluster_extent = Eigen::Vector2d::Zero();  // 1st to 99th percentile
  int visible = 0;   // model points facing the viewpoint and not self-occluded
  int observed = 0;  // of those, with a verdict (confirmed, violated or contradicted)
  double bin = 0;    // metres: line-of-sight image bin at the cluster's depth
};

// The points of one cloud around one cluster, in the cluster's line-of-sight
// image, prepared once per cluster and reused for every hypothesis.
class SceneFitter {
 public:
  // `cluster` indexes `cloud`; `viewpoint` is the sensor origin in the
  // cloud's frame; `table` (normal up) is in the same frame when known.
  // `reach` (metres) is the largest model diameter that will be tested: the
  // points within that of the cluster in the image are kept. Throws
  // kg::ArgumentError for an empty cluster or indices out of range.
  SceneFitter(const PointCloud& cloud, const std::vector<int>& cluster,
              const Eigen::Vector3f& viewpoint,
              const std::optional<Eigen::Hyperplane<float, 3>>& table, double reach);

  // Verifies model `model` at pose X_SO (S: the cloud's frame).
  SceneFit Verify(const PpfModel& model, const Pose& X_SO,
                  const SceneFitOptions& options = {}) const;

  double point_spacing() const { return spacing_; }

 private:
  struct Projected {
    float u, v, depth;
    bool in_cluster;
  };
  // Image coordinate of a point on axis k, metres at the cluster's depth.
  float Across(const Eigen::Vector3f& p, int k) const;
  Eigen::Vector3f viewpoint_, forward_, right_, down_;
  Eigen::Vector3f axis_[2];  // extent axes: across the table (or right_), then up it (or down_)
  std::optional<Eigen::Hyperplane<float, 3>> table_;
  std::vector<Projected> scene_;  // cloud points near the cluster in the image
  Eigen::Matrix3Xf cluster_;      // (3 x <= max) cluster points, evenly strided
  double spacing_ = 0;            // metres: median nearest-neighbour distance in the cluster
  double depth_ = 0;              // metres: the cluster centroid's depth along forward_
  float cluster_top_ = 0;         // metres above the table (98th percentile)
  float cluster_bottom_ = 0;      // metres above the table (2nd percentile)
  Eigen::Vector2d cluster_extent_ = Eigen::Vector2d::Zero();
};

}  // namespace kg
