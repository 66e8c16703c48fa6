#pragma once
// The 3-D page of a cloud and what `kgrasp detect` finds in it
// (`kgrasp view --cloud F --bundles DIR`): the same perception functions
// (runtime/perception/cloud_detection.h: SegmentCloud, DetectCloud), then the
// points coloured by cluster (grey: table and clutter), each detected model
// drawn at its pose with its name and score (its collision mesh when its
// bundle has one, else its PPF model's surface samples), the table plane,
// and every unknown cluster boxed in red with its best candidate. The cloud
// frame is the page's frame (a sensor cloud's camera frame C), metres.

#include <filesystem>
#include <string>

#include "runtime/perception/cloud_detection.h"
#include "runtime/perception/sensor_cloud.h"
#include "view/view_page.h"

namespace kg::view {

struct DetectionViewOptions {
  CloudDetectionOptions detection;  // as `kgrasp detect` takes them (units, viewpoint, table)
  int max_points = 100000;          // cloud points written into the page (evenly strided), >= 1
  bool IsValid(std::string* error) const;
};

struct DetectionView {
  ViewPage page{""};
  CloudDetection detection;         // what DetectCloud returned
  std::vector<std::string> models;  // model names, in the order the clusters' indices use
  int points_drawn = 0;             // cloud points written into the page
};

// Throws what ReadSensorCloud, LoadPpfModelFolder, SegmentCloud and
// DetectCloud throw (kg::InputError naming the file), kg::ArgumentError for
// invalid options.
DetectionView ViewDetection(const SensorSource& source, const std::filesystem::path& bundles,
                            const DetectionViewOptions& options = {});

}  // namespace kg::view
