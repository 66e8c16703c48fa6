#pragma once
// Pose detection in one point cloud, as `kgrasp detect` runs it, in two
// stages: SegmentCloud (the units of the coordinates, told or guessed from
// their size, then table-top segmentation into clusters) and DetectCloud
// (PPF detection against every model in each cluster, then the decision the
// grasping pipeline makes too: upright prior, snapping, verification, or
// "unknown" (cluster_interpretation.h); the clusters spread over the
// cores). The first needs no model, so that a caller may segment while the
// models load. A cloud without a table (one object, or a cluster cut out by
// hand) is a single cluster. Poses are in the frame of the cloud (a sensor
// cloud's camera frame: X_CO).
//
//   const CloudDetectionOptions options;
//   CloudSegmentation scene = SegmentCloud(std::move(cloud), options);
//   const CloudDetection r = DetectCloud(models, std::move(scene), options);
//   for (const ClusterDetection& c : r.clusters) use(c.interpretation.object);

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "runtime/geometry/point_cloud.h"
#include "runtime/perception/cluster_interpretation.h"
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
  // and the side of a surface that is seen. It replaces
  // segmentation.viewpoint and detection.scene.viewpoint.
  Eigen::Vector3f viewpoint = Eigen::Vector3f::Zero();
  bool segment_table = true;     // false: the whole cloud is one cluster
  TableTopOptions segmentation;  // defaults: the table-top segmenter's
  DetectorOptions detection;     // defaults: the detector's (overlap suppression is off: one
                                 // cluster is one object)
  InterpretationOptions interpretation;  // upright prior, snapping, verification
  int threads = 0;  // threads detecting clusters (0: one per core); the results do not depend on it
  std::string source = "cloud";  // what errors name: the file the cloud came from
  bool IsValid(std::string* error) const;
};

// A cloud in metres and its clusters, before detection.
struct CloudSegmentation {
  PointCloud cloud;                      // the input, scaled to metres
  CloudUnit units = CloudUnit::kMetres;  // units of the input coordinates: kMetres or kMillimetres
  // Status, plane (cloud frame, metres, valid unless kNoPlane) and timings;
  // kNoPlane too when segment_table is false. Its clusters are moved into
  // `clusters`.
  TableTopResult table;
  // Cloud indices, largest cluster first; when there is no plane, one
  // cluster of every valid point (none when no point is valid).
  std::vector<std::vector<int>> clusters;
  double segmentation_ms = 0;  // wall clock
};

// One cluster and what was detected in it.
struct ClusterDetection {
  std::vector<int> indices;              // points of the cloud in the cluster
  DetectionResult result;                // hypotheses best first, CPU time per stage, scene summary
  ClusterInterpretation interpretation;  // what the cluster is: a model at a pose, or unknown
};

struct CloudDetection {
  CloudUnit units = CloudUnit::kMetres;    // as in CloudSegmentation
  Eigen::Index points = 0;                 // points in the cloud, valid or not
  TableTopResult table;                    // as in CloudSegmentation
  std::vector<ClusterDetection> clusters;  // in the order of CloudSegmentation::clusters
  double segmentation_ms = 0;              // wall clock
  double detection_ms = 0;                 // wall clock, every cluster
  int threads = 0;                         // threads that detected
};

// Throws kg::ArgumentError for invalid options or an organised cloud whose
// size is not width x height; kg::InputError naming options.source for a
// cloud without a valid point and when no table is plausible: no plane and
// the points span more than a table-top scene (a millimetre cloud read as
// metres) or less than an object (the reverse), or the one plane puts the
// viewpoint under the table top (more points over the table's footprint on
// the far side of the plane than on the viewpoint's). PCL's console
// messages are silenced.
CloudSegmentation SegmentCloud(PointCloud cloud, const CloudDetectionOptions& options = {});

// Throws kg::ArgumentError for no models, a null model or invalid options.
CloudDetection DetectCloud(const std::vector<std::shared_ptr<const PpfModel>>& models,
                           CloudSegmentation scene, const CloudDetectionOptions& options = {});

}  // namespace kg
