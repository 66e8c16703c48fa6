#include "runtime/perception/cloud_detection.h"

#include <pcl/console/print.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <sstream>
#include <system_error>
#include <thread>

#include "runtime/common/error.h"

namespace kg {
namespace {

// Largest and smallest spans of a cloud's points that a table top or an
// object on one can have, metres.
constexpr float kMaxSceneExtent = 20.0f;
constexpr float kMinSceneExtent = 0.015f;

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

// Largest coordinate extent of the valid points, metres.
float Extent(const PointCloud& cloud) {
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::infinity());
  Eigen::Vector3f hi = -lo;
  for (Eigen::Index i = 0; i < cloud.size(); ++i) {
    if (!cloud.valid(i)) continue;
    lo = lo.cwiseMin(cloud.points.col(i));
    hi = hi.cwiseMax(cloud.points.col(i));
  }
  return (hi - lo).maxCoeff();
}

// 2-D convex hull (Andrew's monotone chain), counter-clockwise.
std::vector<Eigen::Vector2f> ConvexHull(std::vector<Eigen::Vector2f> p) {
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2f& a, const Eigen::Vector2f& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (p.size() < 3) return p;
  const auto cross = [](const Eigen::Vector2f& o, const Eigen::Vector2f& a,
                        const Eigen::Vector2f& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Eigen::Vector2f> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

bool InsideConvex(const std::vector<Eigen::Vector2f>& hull, const Eigen::Vector2f& q) {
  if (hull.size() < 3) return false;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2f a = hull[i], b = hull[(i + 1) % hull.size()];
    if ((b - a).x() * (q - a).y() - (b - a).y() * (q - a).x() < 0) return false;
  }
  return true;
}

// Objects stand on a table: over the table's footprint (the convex hull of
// its inliers) a sensor sees the points between min_height and max_height
// on its own side of the plane; what lies under the table top is hidden by
// it. Throws kg::InputError naming `source` when the far side holds more
// such points than the near side: the viewpoint is on the wrong side.
void CheckTableSide(const PointCloud& cloud, const TableTopResult& table,
                    const TableTopOptions& seg, const Eigen::Vector3f& viewpoint,
                    const std::string& source) {
  const Eigen::Vector3f n = table.normal;
  const Eigen::Vector3f e1 =
      n.cross(std::abs(n.x()) < 0.9f ? Eigen::Vector3f::UnitX() : Eigen::Vector3f::UnitY())
          .normalized();
  const Eigen::Vector3f e2 = n.cross(e1);
  constexpr float kCell = 0.01f;
  constexpr Eigen::Index kMaxPoints = 60000;
  const Eigen::Index stride = std::max<Eigen::Index>(1, cloud.size() / kMaxPoints);
  std::vector<Eigen::Vector2f> cells;
  std::vector<long long> seen;
  for (Eigen::Index i = 0; i < cloud.size(); i += stride) {
    if (!cloud.valid(i)) continue;
    const Eigen::Vector3f p = cloud.points.col(i);
    if (std::abs(n.dot(p) + table.offset) > seg.plane_distance) continue;
    const long long cu = static_cast<long long>(std::floor(e1.dot(p) / kCell));
    const long long cv = static_cast<long long>(std::floor(e2.dot(p) / kCell));
    seen.push_back(cu * 4000037LL + cv);
    cells.emplace_back((cu + 0.5f) * kCell, (cv + 0.5f) * kCell);
  }
  std::vector<std::size_t> order(seen.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return seen[a] < seen[b]; });
  std::vector<Eigen::Vector2f> unique;
  for (std::size_t k = 0; k < order.size(); ++k) {
    if (k == 0 || seen[order[k]] != seen[order[k - 1]]) unique.push_back(cells[order[k]]);
  }
  const std::vector<Eigen::Vector2f> hull = ConvexHull(std::move(unique));
  int near_side = 0, far_side = 0;
  for (Eigen::Index i = 0; i < cloud.size(); i += stride) {
    if (!cloud.valid(i)) continue;
    const Eigen::Vector3f p = cloud.points.col(i);
    const float h = n.dot(p) + table.offset;
    if (std::abs(h) < seg.min_height || std::abs(h) > seg.max_height) continue;
    if (!InsideConvex(hull, {e1.dot(p), e2.dot(p)})) continue;
    (h > 0 ? near_side : far_side) += 1;
  }
  constexpr int kMinEvidence = 100;
  if (far_side >= kMinEvidence && far_side > 2 * near_side) {
    std::ostringstream why;
    why << source << ": no table is plausible from the viewpoint (" << viewpoint.x() << ", "
        << viewpoint.y() << ", " << viewpoint.z()
        << "): the only plane puts the viewpoint under the table top, with " << far_side
        << " sampled points over the table on the other side against " << near_side
        << " on its own; give the sensor origin in the cloud's frame with --viewpoint x,y,z "
           "(default 0,0,0, the camera frame)";
    throw InputError(why.str());
  }
}

// Detects in every cluster, on up to `threads` threads (this one included),
// each with a workspace of its own; cluster c's result goes to clusters[c],
// whichever thread detects it. Returns the number of threads used.
int DetectClusters(const Detector& detector, const PointCloud& cloud,
                   const std::optional<Eigen::Hyperplane<float, 3>>& table,
                   const CloudDetectionOptions& options, int threads,
                   std::vector<ClusterDetection>* clusters) {
  const int n = static_cast<int>(clusters->size());
  threads = std::max(1, std::min(threads, n));
  std::atomic<int> next{0};
  std::vector<std::exception_ptr> errors(n);
  const auto work = [&] {
    DetectorWorkspace ws;
    for (int c = next++; c < n; c = next++) {
      try {
        ClusterDetection& cd = (*clusters)[c];
        cd.result = detector.Detect(cloud, &cd.indices, ws);
        cd.interpretation = InterpretCluster(detector, cd.result, cloud, cd.indices,
                                             options.viewpoint, table, options.interpretation, ws);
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
  } else if (!interpretation.IsValid(&sub)) {
    why = "interpretation: " + sub;
  }
  if (why.empty()) return true;
  if (error) *error = why;
  return false;
}

CloudSegmentation SegmentCloud(PointCloud cloud, const CloudDetectionOptions& options) {
  std::string why;
  KG_CHECK_ARG(options.IsValid(&why), "options: ", why);
  const auto t0 = std::chrono::steady_clock::now();
  // PCL's own messages would reach the user's terminal; kgrasp reports what matters itself.
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  CloudSegmentation out;
  if (CountValid(cloud) == 0) {
    throw InputError(options.source + ": no valid point in " + std::to_string(cloud.size()) +
                     " points (every point is NaN)");
  }
  out.units = options.units == CloudUnit::kAuto ? GuessUnit(cloud) : options.units;
  if (out.units == CloudUnit::kMillimetres) cloud.points *= 0.001f;
  out.table.status = TableTopStatus::kNoPlane;
  if (options.segment_table) {
    TableTopOptions segmentation = options.segmentation;
    segmentation.viewpoint = options.viewpoint;
    out.table = SegmentTableTop(cloud, segmentation);
    const float extent = Extent(cloud);
    std::ostringstream why;
    why.precision(3);
    if (out.table.status == TableTopStatus::kNoPlane && extent > kMaxSceneExtent) {
      why << options.source << ": no table is plausible: in " << ToString(out.units)
          << " the points span " << extent
          << " m, more than any table-top scene; if the cloud is in millimetres, say --units mm";
      throw InputError(why.str());
    }
    if (out.table.status == TableTopStatus::kNoPlane && extent < kMinSceneExtent) {
      why << options.source << ": no table is plausible: in " << ToString(out.units)
          << " the points span " << extent * 1000
          << " mm, less than any object; if the cloud is in metres, say --units m";
      throw InputError(why.str());
    }
    if (out.table.status != TableTopStatus::kNoPlane)
      CheckTableSide(cloud, out.table, segmentation, options.viewpoint, options.source);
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
  detector_options.suppress_overlaps = false;  // one cluster is one object
  const Detector detector(models, detector_options);
  CloudDetection out;
  out.units = scene.units;
  out.points = scene.cloud.size();
  out.table = std::move(scene.table);
  out.segmentation_ms = scene.segmentation_ms;
  for (std::vector<int>& c : scene.clusters) out.clusters.push_back({std::move(c), {}, {}});
  const auto t0 = std::chrono::steady_clock::now();
  const int threads =
      options.threads > 0 ? options.threads : static_cast<int>(std::thread::hardware_concurrency());
  std::optional<Eigen::Hyperplane<float, 3>> table;
  if (out.table.status != TableTopStatus::kNoPlane)
    table = Eigen::Hyperplane<float, 3>(out.table.normal, out.table.offset);
  out.threads = DetectClusters(detector, scene.cloud, table, options, threads, &out.clusters);
  out.detection_ms = MsSince(t0);
  return out;
}

}  // namespace kg
