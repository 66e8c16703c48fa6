#include "runtime/segmentation/table_top_segmenter.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
// PCL's algorithms are compiled here from their template headers rather than
// taken from libpcl_segmentation/libpcl_features, whose symbol relocations
// alone cost about 90 ms at every process start; only libpcl_common is linked.
#define PCL_NO_PRECOMPILE
#include <pcl/ModelCoefficients.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/sac_segmentation.h>

#include "runtime/common/error.h"
#include "runtime/segmentation/organised_clusters.h"

namespace kg {

bool TableTopOptions::IsValid(std::string* error) const {
  std::ostringstream why;
  if (!(plane_distance > 0))
    why << "plane_distance must be positive, got " << plane_distance;
  else if (plane_iterations < 1)
    why << "plane_iterations must be >= 1, got " << plane_iterations;
  else if (ransac_points < 3)
    why << "ransac_points must be >= 3, got " << ransac_points;
  else if (!(min_plane_fraction >= 0) || min_plane_fraction > 1)
    why << "min_plane_fraction must be in [0, 1], got " << min_plane_fraction;
  else if (!(min_plane_size >= 0))
    why << "min_plane_size must be >= 0, got " << min_plane_size;
  else if (!(min_height >= 0) || !(max_height > min_height))
    why << "need 0 <= min_height < max_height, got " << min_height << " and " << max_height;
  else if (!(noise_sigmas >= 0) || !std::isfinite(noise_sigmas))
    why << "noise_sigmas must be >= 0, got " << noise_sigmas;
  else if (!(support_gap >= 0) || !(fragment_distance >= 0))
    why << "support_gap and fragment_distance must be >= 0, got " << support_gap << " and "
        << fragment_distance;
  else if (blob_points < 0)
    why << "blob_points must be >= 0, got " << blob_points;
  else if (!(cluster_tolerance > 0))
    why << "cluster_tolerance must be positive, got " << cluster_tolerance;
  else if (min_cluster_points < 1 || max_cluster_points < min_cluster_points)
    why << "need 1 <= min_cluster_points <= max_cluster_points, got " << min_cluster_points
        << " and " << max_cluster_points;
  else if (!viewpoint.allFinite())
    why << "viewpoint must be finite";
  if (why.tellp() == 0) return true;
  if (error) *error = why.str();
  return false;
}

const char* ToString(TableTopStatus status) {
  switch (status) {
    case TableTopStatus::kOk:
      return "ok";
    case TableTopStatus::kEmptyScene:
      return "empty scene";
    case TableTopStatus::kNoPlane:
      return "no plane";
  }
  return "?";
}

PointCloud ExtractPoints(const PointCloud& cloud, const std::vector<int>& indices) {
  PointCloud out;
  const Eigen::Index n = static_cast<Eigen::Index>(indices.size());
  out.points.resize(3, n);
  if (cloud.has_normals()) out.normals.resize(3, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    KG_CHECK_ARG(indices[k] >= 0 && indices[k] < cloud.size(), "index ", indices[k],
                 " out of range [0, ", cloud.size(), ")");
    out.points.col(k) = cloud.points.col(indices[k]);
    if (cloud.has_normals()) out.normals.col(k) = cloud.normals.col(indices[k]);
  }
  out.width = static_cast<int>(n);
  out.height = 1;
  return out;
}

namespace {

using Clock = std::chrono::steady_clock;
double Ms(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

// Table noise as a function of the range r from the viewpoint: sigma(r) =
// c0 + c2 r^2, metres.
struct NoiseModel {
  float c0 = 0, c2 = 0;
};

NoiseModel FitTableNoise(const pcl::PointCloud<pcl::PointXYZ>& sample, const Eigen::Vector3f& n,
                         float d, const TableTopOptions& options) {
  constexpr int kBins = 40;
  constexpr float kBinWidth = 0.1f;  // metres of range per bin
  constexpr int kMinPerBin = 30;
  const float depth = 4.0f * static_cast<float>(options.plane_distance);
  double sum[kBins] = {}, count[kBins] = {};
  for (const pcl::PointXYZ& q : sample) {
    const Eigen::Vector3f p = q.getVector3fMap();
    const float h = n.dot(p) + d;
    if (!(h < 0) || h < -depth) continue;
    const int bin = static_cast<int>((p - options.viewpoint).norm() / kBinWidth);
    if (bin >= kBins) continue;
    sum[bin] += static_cast<double>(h) * h;
    count[bin] += 1;
  }
  // Weighted least squares of sigma = c0 + c2 r^2 over the bins.
  Eigen::Matrix2d a = Eigen::Matrix2d::Zero();
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
  int bins = 0;
  for (int k = 0; k < kBins; ++k) {
    if (count[k] < kMinPerBin) continue;
    const double r = (k + 0.5) * kBinWidth;
    const Eigen::Vector2d x(1.0, r * r);
    a += count[k] * x * x.transpose();
    b += count[k] * x * std::sqrt(sum[k] / count[k]);
    ++bins;
  }
  NoiseModel m;
  if (bins >= 2) {
    const Eigen::Vector2d c = a.ldlt().solve(b);
    if (c.allFinite() && c[1] >= 0) {
      m.c0 = static_cast<float>(c[0]);
      m.c2 = static_cast<float>(c[1]);
    }
  }
  if (m.c0 == 0 && m.c2 == 0 && bins >= 1) m.c0 = static_cast<float>(b[0] / a(0, 0));
  return m;
}

// Smallest distance between the points of clusters a and b, each strided
// to at most a few hundred points.
float ClusterGap(const PointCloud& cloud, const std::vector<int>& a, const std::vector<int>& b) {
  const std::size_t sa = std::max<std::size_t>(1, a.size() / 200);
  const std::size_t sb = std::max<std::size_t>(1, b.size() / 800);
  float best = std::numeric_limits<float>::infinity();
  for (std::size_t i = 0; i < a.size(); i += sa) {
    const Eigen::Vector3f p = cloud.points.col(a[i]);
    for (std::size_t j = 0; j < b.size(); j += sb)
      best = std::min(best, (cloud.points.col(b[j]) - p).squaredNorm());
  }
  return std::sqrt(best);
}

// The point's projection onto the table plane n.p + d = 0.
Eigen::Vector3f OnPlane(const Eigen::Vector3f& p, const Eigen::Vector3f& n, float d) {
  return p - n * (n.dot(p) + d);
}

// The standing cluster (not gone) under a floating fragment: the one whose
// footprint on the table, widened by fragment_distance, holds the
// fragment's centroid seen from above, nearest first; or -1. Something
// sizeable that floats over an object is a part of it the sensor saw apart
// (a wine glass's bowl over its foot when the thin stem has no returns).
int SupportingCluster(const PointCloud& cloud, const Eigen::Vector3f& n, float d,
                      const std::vector<int>& frag, const std::vector<std::vector<int>>& clusters,
                      const std::vector<bool>& stands, const std::vector<bool>& gone,
                      const TableTopOptions& options) {
  Eigen::Vector3f cf = Eigen::Vector3f::Zero();
  for (int i : frag) cf += OnPlane(cloud.points.col(i), n, d);
  cf /= static_cast<float>(frag.size());
  int host = -1;
  float best = std::numeric_limits<float>::infinity();
  for (std::size_t h = 0; h < clusters.size(); ++h) {
    if (!stands[h] || gone[h] || clusters[h].empty()) continue;
    Eigen::Vector3f ch = Eigen::Vector3f::Zero();
    for (int i : clusters[h]) ch += OnPlane(cloud.points.col(i), n, d);
    ch /= static_cast<float>(clusters[h].size());
    float radius = 0;
    for (int i : clusters[h]) {
      radius = std::max(radius, (OnPlane(cloud.points.col(i), n, d) - ch).norm());
    }
    const float offset = (cf - ch).norm();
    if (offset <= radius + static_cast<float>(options.fragment_distance) && offset < best) {
      best = offset;
      host = static_cast<int>(h);
    }
  }
  return host;
}

// Clusters (largest first) that do not reach down to the table are
// fragments: one within fragment_distance of a cluster that stands joins
// the nearest (a mug's handle seen apart from its body, a wine glass's bowl
// apart from its stem), else one of at least blob_points floating over a
// standing cluster joins it (SupportingCluster); one that joins none and is smaller than
// blob_points is a stray blob (flying pixels at depth edges) and is
// dropped. A cluster stands when its lowest point is within support_gap of
// the height where objects begin (min_height, or the table noise there).
void MergeFragments(const PointCloud& cloud, const Eigen::Vector3f& n, float d,
                    const NoiseModel& noise, const TableTopOptions& options,
                    std::vector<std::vector<int>>* clusters) {
  const std::size_t count = clusters->size();
  std::vector<bool> stands(count, false);
  for (std::size_t c = 0; c < count; ++c) {
    float clearance = std::numeric_limits<float>::infinity();
    for (int i : (*clusters)[c]) {
      const Eigen::Vector3f p = cloud.points.col(i);
      const float r2 = (p - options.viewpoint).squaredNorm();
      const float base =
          std::max(static_cast<float>(options.min_height),
                   static_cast<float>(options.noise_sigmas) * (noise.c0 + noise.c2 * r2));
      clearance = std::min(clearance, n.dot(p) + d - base);
    }
    stands[c] = clearance <= options.support_gap;
  }
  std::vector<bool> gone(count, false);
  for (std::size_t f = count; f-- > 0;) {
    if (stands[f]) continue;
    const std::vector<int>& frag = (*clusters)[f];
    int host = -1;
    float best = static_cast<float>(options.fragment_distance);
    for (std::size_t h = 0; h < count; ++h) {
      if (h == f || gone[h] || !stands[h]) continue;
      const float gap = ClusterGap(cloud, frag, (*clusters)[h]);
      if (gap <= best) best = gap, host = static_cast<int>(h);
    }
    if (host < 0 && static_cast<int>(frag.size()) >= options.blob_points)
      host = SupportingCluster(cloud, n, d, frag, *clusters, stands, gone, options);
    if (host >= 0) {
      std::vector<int>& into = (*clusters)[host];
      into.insert(into.end(), frag.begin(), frag.end());
      std::sort(into.begin(), into.end());
      gone[f] = true;
    } else if (static_cast<int>(frag.size()) < options.blob_points) {
      gone[f] = true;
    }
  }
  std::vector<std::vector<int>> kept;
  for (std::size_t c = 0; c < count; ++c) {
    if (!gone[c]) kept.push_back(std::move((*clusters)[c]));
  }
  std::stable_sort(
      kept.begin(), kept.end(),
      [](const std::vector<int>& a, const std::vector<int>& b) { return a.size() > b.size(); });
  *clusters = std::move(kept);
}

}  // namespace

struct TableTopSegmenter::Buffers {
  std::vector<int> valid;  // (valid) cloud indices
  pcl::PointCloud<pcl::PointXYZ>::Ptr sample{new pcl::PointCloud<pcl::PointXYZ>};  // RANSAC subset
  pcl::PointCloud<pcl::PointXYZ>::Ptr points{
      new pcl::PointCloud<pcl::PointXYZ>};          // clustering input
  pcl::IndicesPtr above{new pcl::Indices};          // cloud indices above the plane
  pcl::IndicesPtr cluster_input{new pcl::Indices};  // into `points`
  std::vector<int> plane_sample;                    // subset rows near the plane
  OrganisedClusterWorkspace organised;              // image-space clustering
  int reserved = 0;                                 // points Reserve() sized for
};

TableTopSegmenter::TableTopSegmenter(const TableTopOptions& options)
    : options_(options), buffers_(std::make_unique<Buffers>()) {
  std::string why;
  KG_CHECK_ARG(options_.IsValid(&why), "options: ", why);
}
TableTopSegmenter::~TableTopSegmenter() = default;
TableTopSegmenter::TableTopSegmenter(TableTopSegmenter&&) noexcept = default;
TableTopSegmenter& TableTopSegmenter::operator=(TableTopSegmenter&&) noexcept = default;

void TableTopSegmenter::Reserve(int points) {
  KG_CHECK_ARG(points >= 0, "Reserve: negative point count ", points);
  Buffers& b = *buffers_;
  if (points <= b.reserved) return;
  b.reserved = points;
  const auto touch = [](auto& v, int n) {  // writes every element, then keeps the capacity
    v.resize(n);
    v.clear();
  };
  const int subset = std::min(points, options_.ransac_points);
  touch(b.valid, points);
  touch(*b.above, points);
  touch(*b.cluster_input, points);
  touch(b.plane_sample, subset);
  b.points->resize(points);
  b.organised.parent.resize(points);
  b.organised.root_cluster.resize(points);
  b.sample->resize(subset);
  b.sample->clear();
}

TableTopResult SegmentTableTop(const PointCloud& cloud, const TableTopOptions& options) {
  return TableTopSegmenter(options).Segment(cloud);
}

TableTopResult TableTopSegmenter::Segment(const PointCloud& cloud) {
  const TableTopOptions& options = options_;
  Buffers& b = *buffers_;
  KG_CHECK_ARG(
      !cloud.organised() || static_cast<Eigen::Index>(cloud.width) * cloud.height == cloud.size(),
      "organised cloud of ", cloud.width, " x ", cloud.height, " pixels has ", cloud.size(),
      " points");
  TableTopResult result;
  const auto t0 = Clock::now();
  std::vector<int>& valid = b.valid;
  valid.clear();
  for (Eigen::Index i = 0; i < cloud.size(); ++i) {
    if (cloud.valid(i)) valid.push_back(static_cast<int>(i));
  }
  result.valid_points = static_cast<int>(valid.size());
  if (valid.size() < 3) {
    result.status = valid.empty() ? TableTopStatus::kEmptyScene : TableTopStatus::kNoPlane;
    return result;
  }
  // RANSAC on an evenly strided subset (PCL's SAC is seeded deterministically).
  const std::size_t stride = std::max<std::size_t>(1, valid.size() / options.ransac_points);
  pcl::PointCloud<pcl::PointXYZ>& sample = *b.sample;
  sample.clear();
  for (std::size_t k = 0; k < valid.size(); k += stride) {
    const auto p = cloud.points.col(valid[k]);
    sample.push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  }
  pcl::SACSegmentation<pcl::PointXYZ> sac;
  sac.setModelType(pcl::SACMODEL_PLANE);
  sac.setMethodType(pcl::SAC_RANSAC);
  sac.setDistanceThreshold(options.plane_distance);
  sac.setMaxIterations(options.plane_iterations);
  sac.setOptimizeCoefficients(false);
  sac.setInputCloud(b.sample);
  pcl::PointIndices sample_inliers;
  pcl::ModelCoefficients coefficients;
  sac.segment(sample_inliers, coefficients);
  if (coefficients.values.size() != 4 || sample_inliers.indices.size() < 3) {
    result.status = TableTopStatus::kNoPlane;
    result.plane_ms = Ms(t0, Clock::now());
    return result;
  }
  // Least-squares plane through the subset's inliers, twice (the second
  // pass with the refined plane), and its extent along the two in-plane
  // principal axes.
  Eigen::Vector3f n(coefficients.values[0], coefficients.values[1], coefficients.values[2]);
  float d = coefficients.values[3] / n.norm();
  n.normalize();
  const float band = static_cast<float>(options.plane_distance);
  bool large_enough = false;
  for (int pass = 0; pass < 2; ++pass) {
    b.plane_sample.clear();
    Eigen::Vector3f mean = Eigen::Vector3f::Zero();
    for (int k = 0; k < static_cast<int>(sample.size()); ++k) {
      const Eigen::Vector3f q = sample[k].getVector3fMap();
      if (std::abs(n.dot(q) + d) <= band) {
        b.plane_sample.push_back(k);
        mean += q;
      }
    }
    if (b.plane_sample.size() < 3) break;
    mean /= static_cast<float>(b.plane_sample.size());
    Eigen::Matrix3f cov = Eigen::Matrix3f::Zero();
    for (int k : b.plane_sample) {
      const Eigen::Vector3f q = sample[k].getVector3fMap() - mean;
      cov.noalias() += q * q.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f> eig(cov);
    n = eig.eigenvectors().col(0).normalized();
    d = -n.dot(mean);
    if (pass == 1) {
      large_enough = true;
      for (int axis = 1; axis <= 2; ++axis) {
        const Eigen::Vector3f a = eig.eigenvectors().col(axis);
        float lo = 1e30f, hi = -1e30f;
        for (int k : b.plane_sample) {
          const float s = a.dot(sample[k].getVector3fMap());
          lo = std::min(lo, s), hi = std::max(hi, s);
        }
        if (hi - lo < options.min_plane_size) large_enough = false;
      }
    }
  }
  if (n.dot(options.viewpoint) + d < 0) {
    n = -n;
    d = -d;
  }
  result.normal = n;
  result.offset = d;
  // The table's depth noise by range: a sensor's axial noise grows with
  // depth (about quadratically for structured light and stereo), so a fixed
  // height above the plane lets far table points through on a noisy frame.
  // Points below the plane are table noise alone (nothing stands under
  // it): sigma^2(r) = mean h^2 of those, per range bin, fitted by
  // sigma = c0 + c2 r^2 and floored by min_height.
  const NoiseModel noise = FitTableNoise(sample, n, d, options);
  result.noise_c0 = noise.c0;
  result.noise_c2 = noise.c2;
  // One pass over every valid point: the plane's inliers, and the points above it.
  pcl::Indices& above = *b.above;
  above.clear();
  int inliers = 0;
  const float k = static_cast<float>(options.noise_sigmas);
  const float min_height = static_cast<float>(options.min_height);
  for (int i : valid) {
    const Eigen::Vector3f p = cloud.points.col(i);
    const float h = n.dot(p) + d;
    if (std::abs(h) <= band) ++inliers;
    if (h >= options.max_height || h <= min_height) continue;
    const float r2 = (p - options.viewpoint).squaredNorm();
    if (h > k * (noise.c0 + noise.c2 * r2)) above.push_back(i);
  }
  result.plane_inliers = inliers;
  result.plane_ms = Ms(t0, Clock::now());
  if (!large_enough || inliers < options.min_plane_fraction * valid.size()) {
    result.status = TableTopStatus::kNoPlane;
    return result;
  }
  // The points above the plane, clustered: on an organised cloud by linking
  // neighbouring pixels (organised_clusters.h), otherwise PCL's Euclidean
  // clustering over a k-d tree of those points.
  const auto t1 = Clock::now();
  if (static_cast<int>(above.size()) < options.min_cluster_points) {
    result.status = TableTopStatus::kEmptyScene;
    result.cluster_ms = Ms(t1, Clock::now());
    return result;
  }
  if (cloud.organised()) {
    OrganisedClusterOptions oc;
    oc.tolerance = static_cast<float>(options.cluster_tolerance);
    oc.min_points = options.min_cluster_points;
    oc.max_points = options.max_cluster_points;
    // Two neighbours' depths differ by sqrt(2) sigma: linked up to 3 of those.
    oc.noise_k = 3.0f * std::sqrt(2.0f);
    oc.noise_c0 = noise.c0;
    oc.noise_c2 = noise.c2;
    oc.viewpoint = options.viewpoint;
    result.clusters = OrganisedEuclideanClusters(cloud, above, oc, b.organised);
  } else {
    pcl::PointCloud<pcl::PointXYZ>& points = *b.points;
    points.clear();
    b.cluster_input->resize(above.size());
    for (std::size_t k = 0; k < above.size(); ++k) {
      const auto p = cloud.points.col(above[k]);
      points.push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
      (*b.cluster_input)[k] = static_cast<int>(k);
    }
    pcl::search::Search<pcl::PointXYZ>::Ptr search(new pcl::search::KdTree<pcl::PointXYZ>(false));
    search->setInputCloud(b.points, b.cluster_input);
    pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
    ec.setClusterTolerance(options.cluster_tolerance);
    ec.setMinClusterSize(options.min_cluster_points);
    ec.setMaxClusterSize(options.max_cluster_points);
    ec.setSearchMethod(search);
    ec.setInputCloud(b.points);
    ec.setIndices(b.cluster_input);
    std::vector<pcl::PointIndices> clusters;
    ec.extract(clusters);
    for (const pcl::PointIndices& c : clusters) {
      std::vector<int> ids;
      ids.reserve(c.indices.size());
      for (int k : c.indices) ids.push_back(above[k]);
      std::sort(ids.begin(), ids.end());
      result.clusters.push_back(std::move(ids));
    }
  }
  std::stable_sort(
      result.clusters.begin(), result.clusters.end(),
      [](const std::vector<int>& a, const std::vector<int>& b) { return a.size() > b.size(); });
  MergeFragments(cloud, n, d, noise, options, &result.clusters);
  result.status = result.clusters.empty() ? TableTopStatus::kEmptyScene : TableTopStatus::kOk;
  result.cluster_ms = Ms(t1, Clock::now());
  return result;
}

}  // namespace kg
