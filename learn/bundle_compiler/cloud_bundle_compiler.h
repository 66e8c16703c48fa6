#pragma once
// Detection-only bundles from real sensor data: a point cloud of one object
// (a partial view, e.g. a segmented Kinect frame) becomes a bundle whose only
// section is the PPF model (/ppf). Normals are the file's, or estimated by
// PCA over a radius as the detector estimates the scene's, oriented towards
// the sensor (the PCD VIEWPOINT). The object frame is the cloud's own frame,
// so a detection X_SO maps the model cloud into the scene as given.
// Such a bundle has no grasps, reaching dynamics or collision geometry:
// `kgrasp detect` uses it, the grasping runtime refuses it by name.
//
//   CloudBundleSummary s = CompileCloudBundle("milk_model_view.pcd", {}, "milk.h5");

#include <filesystem>
#include <string>

#include "learn/ppf/ppf_model_builder.h"
#include "runtime/cloud_io/point_cloud_file.h"
#include "runtime/ppf/scene_surflets.h"

namespace kg {

struct CloudBundleOptions {
  std::string name;                       // object name; default: the file's stem
  LengthUnit unit = LengthUnit::kMetres;  // of the file's coordinates
  PpfBuildOptions ppf;                    // Drost mode: a partial view has no axis to prune about
  double normal_radius = 0.008;           // metres: PCA neighbourhood (the detector's default)
  int min_normal_neighbours = 5;          // fewer neighbours: the point is dropped
  int min_points = 100;                   // fewer usable points is an error
  double min_size = 0.02;                 // metres: smallest plausible diameter
  double max_size = 0.60;                 // metres: largest plausible diameter
  std::uint32_t seed = 1;                 // surflet thinning
  bool IsValid(std::string* error) const;
};

struct CloudBundleSummary {
  std::string name;
  std::int64_t points_read = 0;    // finite points in the file
  std::int64_t points_used = 0;    // with a normal
  bool normals_estimated = false;  // false: the file's own normals
  double diameter = 0;             // metres (bounding diagonal of the points)
  PpfBuildSummary ppf;
  double seconds = 0;
  std::string BriefReport() const;
};

// Throws kg::InputError naming the file for an unreadable cloud (ReadPointCloud),
// too few usable points, a size outside [min_size, max_size] (naming the
// likely unit), or an unwritable target; kg::ArgumentError for invalid options.
CloudBundleSummary CompileCloudBundle(const std::filesystem::path& cloud,
                                      const CloudBundleOptions& options,
                                      const std::filesystem::path& output);

}  // namespace kg
