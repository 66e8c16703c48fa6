#pragma once
// Pose detection in one point cloud, as `kgrasp detect` runs it: the units
// of the coordinates (told, or guessed from their size), table-top
// segmentation, then PPF detection against every model in each cluster above
// the table, the clusters spread over the cores. A cloud without a table (one
// object, or a cluster cut out by hand) is treated as a single cluster. Poses
// are in the frame of the cloud (a sensor cloud's camera frame: X_CO).
//
//   const PpfModelFolder folder = LoadPpfModelFolder(bundles);
//   const CloudDetection r = DetectCloud(folder.models, std::move(cloud));
//   for (const ClusterDetection& c : r.clusters) use(c.result.detections);

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "runtime/geometry/point_cloud.h"
#include "runtime/ppf/detector.h"
#include "runtime/ppf/ppf_model.h"
#include "runtime/segmentation/table_top_segmenter.h"

namespace kg {

// Units of a cloud's coordinates.
enum class CloudUnit {
  kAuto,  // millimetres when a coordinate exceeds 50 (no table-top scene spans 50 m), else metres
  kMetres,
  kMillimetres,  // scaled to metres before segmentation
};
// "auto", "m" or "mm".
std::string_view ToString(CloudUnit unit);
std::optional<CloudUnit> ParseCloudUnit(std::string_view text);

struct CloudDetectionOptions {
  CloudUnit units = CloudUnit::kAuto;
  // Sensor origin, cloud frame, metres: the side of the table that is up
  // and the side of a surface that is seen. It replaces segmentation.viewpoint
  // and detection.scene.viewpoint.
  Eigen::Vector3f viewpoint = Eigen::Vector3f::Zero();
  bool segment_table = true;     // false: the whole cloud is one cluster
  TableTopOptions segmentation;  // defaults: the table-top segmenter's
  DetectorOptions detection;     // defaults: the detector's
  int threads = 0;  // threads detecting clusters (0: one per core); the results do not depend on it
  bool IsValid(std::string* error) const;
};

// One cluster and what was detected in it.
struct ClusterDetection {
  std::vector<int> indices;  // points of the cloud in the cluster
  DetectionResult result;    // detections best first, CPU time per stage, scene summary
};

struct CloudDetection {
  CloudUnit units = CloudUnit::kMetres;  // units of the input coordinates: kMetres or kMillimetres
  Eigen::Index points = 0;               // points in the cloud, valid or not
  // The segmentation: status, plane (cloud frame, metres, valid unless
  // kNoPlane) and timings; kNoPlane too when segment_table is false. Its
  // clusters are moved into `clusters`.
  TableTopResult table;
  // Largest first; when there is no plane, one cluster of every valid point
  // (none when the cloud has no valid point).
  std::vector<ClusterDetection> clusters;
  double segmentation_ms = 0;  // wall clock
  double detection_ms = 0;     // wall clock, every cluster
  int threads = 0;             // threads that detected
};

// Throws kg::ArgumentError for no models, a null model, invalid options or
// an organised cloud whose size is not width x height.
CloudDetection DetectCloud(const std::vector<std::shared_ptr<const PpfModel>>& models,
                           PointCloud cloud, const CloudDetectionOptions& options = {});

}  // namespace kg
