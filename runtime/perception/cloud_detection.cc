#include "runtime/perception/cloud_detection.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <system_error>
#include <thread>

#include "runtime/common/error.h"

namespace kg {
namespace {

double MsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// No table-top scene spans 50 m: coordinates that large are millimetres.
CloudUnit GuessUnit(const PointCloud& cloud) {
  float extent = 0;
  for (Eigen::Index i = 0; i < cloud.size(); ++i) {
    if (cloud.valid(i)) extent = std::max(extent, cloud.points.col(i).cwiseAbs().maxCoeff());
  }
  return extent > 50.0f ? CloudUnit::kMillimetres : CloudUnit::kMetres;
}

// Detects in every cluster, on up to `threads` threads (this one included),
// each with a workspace of its own; cluster c's result goes to clusters[c],
// whichever thread detects it. Returns the number of threads used.
int DetectClusters(const Detector& detector, const PointCloud& cloud, int threads,
                   std::vector<ClusterDetection>* clusters) {
  const int n = static_cast<int>(clusters->size());
  threads = std::max(1, std::min(threads, n));
  std::atomic<int> next{0};
  std::vector<std::exception_ptr> errors(n);
  const auto work = [&] {
    DetectorWorkspace ws;
    for (int c = next++; c < n; c = next++) {
      try {
        (*clusters)[c].result = detector.Detect(cloud, &(*clusters)[c].indices, ws);
      } catch (...) {
        errors[c] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> workers;
  for (int t = 1; t < threads; ++t) {
    try {
      workers.emplace_back(work);
    } catch (const std::system_error&) {
      break;  // no more threads to be had: the others do the work
    }
  }
  work();
  for (std::thread& w : workers) w.join();
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }
  return 1 + static_cast<int>(workers.size());
}

}  // namespace

std::string_view ToString(CloudUnit unit) {
  switch (unit) {
    case CloudUnit::kAuto:
      return "auto";
    case CloudUnit::kMetres:
      return "m";
    case CloudUnit::kMillimetres:
      return "mm";
  }
  return "?";
}

std::optional<CloudUnit> ParseCloudUnit(std::string_view text) {
  if (text == "auto") return CloudUnit::kAuto;
  if (text == "m") return CloudUnit::kMetres;
  if (text == "mm") return CloudUnit::kMillimetres;
  return std::nullopt;
}

bool CloudDetectionOptions::IsValid(std::string* error) const {
  std::string why, sub;
  if (!viewpoint.allFinite()) {
    why = "viewpoint must be finite";
  } else if (threads < 0) {
    why = "threads must be >= 0, got " + std::to_string(threads);
  } else if (!segmentation.IsValid(&sub)) {
    why = "segmentation: " + sub;
  } else if (!detection.IsValid(&sub)) {
    why = "detection: " + sub;
  }
  if (why.empty()) return true;
  if (error) *error = why;
  return false;
}

CloudSegmentation SegmentCloud(PointCloud cloud, const CloudDetectionOptions& options) {
  std::string why;
  KG_CHECK_ARG(options.IsValid(&why), "options: ", why);
  const auto t0 = std::chrono::steady_clock::now();
  CloudSegmentation out;
  out.units = options.units == CloudUnit::kAuto ? GuessUnit(cloud) : options.units;
  if (out.units == CloudUnit::kMillimetres) cloud.points *= 0.001f;
  out.table.status = TableTopStatus::kNoPlane;
  if (options.segment_table) {
    TableTopOptions segmentation = options.segmentation;
    segmentation.viewpoint = options.viewpoint;
    out.table = SegmentTableTop(cloud, segmentation);
  }
  if (out.table.status == TableTopStatus::kNoPlane) {
    std::vector<int> valid;
    for (Eigen::Index i = 0; i < cloud.size(); ++i) {
      if (cloud.valid(i)) valid.push_back(static_cast<int>(i));
    }
    if (!valid.empty()) out.clusters.push_back(std::move(valid));
  } else {
    out.clusters = std::move(out.table.clusters);
  }
  out.table.clusters.clear();
  out.cloud = std::move(cloud);
  out.segmentation_ms = MsSince(t0);
  return out;
}

CloudDetection DetectCloud(const std::vector<std::shared_ptr<const PpfModel>>& models,
                           CloudSegmentation scene, const CloudDetectionOptions& options) {
  std::string why;
  KG_CHECK_ARG(options.IsValid(&why), "options: ", why);
  DetectorOptions detector_options = options.detection;
  detector_options.scene.viewpoint = options.viewpoint;
  const Detector detector(models, detector_options);
  CloudDetection out;
  out.units = scene.units;
  out.points = scene.cloud.size();
  out.table = std::move(scene.table);
  out.segmentation_ms = scene.segmentation_ms;
  for (std::vector<int>& c : scene.clusters) out.clusters.push_back({std::move(c), {}});
  const auto t0 = std::chrono::steady_clock::now();
  const int threads =
      options.threads > 0 ? options.threads : static_cast<int>(std::thread::hardware_concurrency());
  out.threads = DetectClusters(detector, scene.cloud, threads, &out.clusters);
  out.detection_ms = MsSince(t0);
  return out;
}

}  // namespace kg
