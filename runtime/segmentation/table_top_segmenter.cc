#include "runtime/segmentation/table_top_segmenter.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include <Eigen/Eigenvalues>
#include <pcl/ModelCoefficients.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/sac_segmentation.h>

#include "runtime/common/error.h"

namespace kg {

bool TableTopOptions::IsValid(std::string* error) const {
  std::ostringstream why;
  if (!(plane_distance > 0)) why << "plane_distance must be positive, got " << plane_distance;
  else if (plane_iterations < 1) why << "plane_iterations must be >= 1, got " << plane_iterations;
  else if (ransac_points < 3) why << "ransac_points must be >= 3, got " << ransac_points;
  else if (!(min_plane_fraction >= 0) || min_plane_fraction > 1) why << "min_plane_fraction must be in [0, 1], got " << min_plane_fraction;
  else if (!(min_plane_size >= 0)) why << "min_plane_size must be >= 0, got " << min_plane_size;
  else if (!(min_height >= 0) || !(max_height > min_height)) why << "need 0 <= min_height < max_height, got " << min_height << " and " << max_height;
  else if (!(cluster_tolerance > 0)) why << "cluster_tolerance must be positive, got " << cluster_tolerance;
  else if (min_cluster_points < 1 || max_cluster_points < min_cluster_points)
    why << "need 1 <= min_cluster_points <= max_cluster_points, got " << min_cluster_points << " and " << max_cluster_points;
  else if (!viewpoint.allFinite()) why << "viewpoint must be finite";
  if (why.tellp() == 0) return true;
  if (error) *error = why.str();
  return false;
}

const char* ToString(TableTopStatus status) {
  switch (status) {
    case TableTopStatus::kOk: return "ok";
    case TableTopStatus::kEmptyScene: return "empty scene";
    case TableTopStatus::kNoPlane: return "no plane";
  }
  return "?";
}

PointCloud ExtractPoints(const PointCloud& cloud, const std::vector<int>& indices) {
  PointCloud out;
  const Eigen::Index n = static_cast<Eigen::Index>(indices.size());
  out.points.resize(3, n);
  if (cloud.has_normals()) out.normals.resize(3, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    KG_CHECK_ARG(indices[k] >= 0 && indices[k] < cloud.size(), "index ", indices[k], " out of range [0, ",
                 cloud.size(), ")");
    out.points.col(k) = cloud.points.col(indices[k]);
    if (cloud.has_normals()) out.normals.col(k) = cloud.normals.col(indices[k]);
  }
  out.width = static_cast<int>(n);
  out.height = 1;
  return out;
}

namespace {

using Clock = std::chrono::steady_clock;
double Ms(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); }

}  // namespace

TableTopResult SegmentTableTop(const PointCloud& cloud, const TableTopOptions& options) {
  std::string why;
  KG_CHECK_ARG(options.IsValid(&why), "options: ", why);
  KG_CHECK_ARG(!cloud.organised() || static_cast<Eigen::Index>(cloud.width) * cloud.height == cloud.size(),
               "organised cloud of ", cloud.width, " x ", cloud.height, " pixels has ", cloud.size(), " points");
  TableTopResult result;
  const auto t0 = Clock::now();
  std::vector<int> valid;
  valid.reserve(cloud.size());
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
  pcl::PointCloud<pcl::PointXYZ>::Ptr sample(new pcl::PointCloud<pcl::PointXYZ>);
  for (std::size_t k = 0; k < valid.size(); k += stride) {
    const auto p = cloud.points.col(valid[k]);
    sample->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  }
  pcl::SACSegmentation<pcl::PointXYZ> sac;
  sac.setModelType(pcl::SACMODEL_PLANE);
  sac.setMethodType(pcl::SAC_RANSAC);
  sac.setDistanceThreshold(options.plane_distance);
  sac.setMaxIterations(options.plane_iterations);
  sac.setOptimizeCoefficients(true);
  sac.setInputCloud(sample);
  pcl::PointIndices sample_inliers;
  pcl::ModelCoefficients coefficients;
  sac.segment(sample_inliers, coefficients);
  if (coefficients.values.size() != 4 || sample_inliers.indices.size() < 3) {
    result.status = TableTopStatus::kNoPlane;
    result.plane_ms = Ms(t0, Clock::now());
    return result;
  }

  // Least-squares plane through the inliers among all valid points.
  Eigen::Vector3f n(coefficients.values[0], coefficients.values[1], coefficients.values[2]);
  float d = coefficients.values[3] / n.norm();
  n.normalize();
  const float band = static_cast<float>(options.plane_distance);
  std::vector<int> inliers;
  for (int pass = 0; pass < 2; ++pass) {
    inliers.clear();
    Eigen::Vector3f mean = Eigen::Vector3f::Zero();
    for (int i : valid) {
      if (std::abs(n.dot(cloud.points.col(i)) + d) <= band) {
        inliers.push_back(i);
        mean += cloud.points.col(i);
      }
    }
    if (inliers.size() < 3) break;
    mean /= static_cast<float>(inliers.size());
    Eigen::Matrix3f cov = Eigen::Matrix3f::Zero();
    for (int i : inliers) {
      const Eigen::Vector3f q = cloud.points.col(i) - mean;
      cov.noalias() += q * q.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f> eig(cov);
    n = eig.eigenvectors().col(0).normalized();
    d = -n.dot(mean);
    if (pass == 1) {
      // Extent along the two in-plane principal axes.
      for (int axis = 1; axis <= 2; ++axis) {
        const Eigen::Vector3f a = eig.eigenvectors().col(axis);
        float lo = 1e30f, hi = -1e30f;
        for (int i : inliers) {
          const float s = a.dot(cloud.points.col(i));
          lo = std::min(lo, s), hi = std::max(hi, s);
        }
        if (hi - lo < options.min_plane_size) inliers.clear();
      }
    }
  }
  if (n.dot(options.viewpoint) + d < 0) {
    n = -n;
    d = -d;
  }
  result.normal = n;
  result.offset = d;
  result.plane_inliers = static_cast<int>(inliers.size());
  result.plane_ms = Ms(t0, Clock::now());
  if (inliers.empty() || inliers.size() < options.min_plane_fraction * valid.size()) {
    result.status = TableTopStatus::kNoPlane;
    return result;
  }

  // Points above the plane, clustered.
  const auto t1 = Clock::now();
  std::vector<int> above;
  pcl::PointCloud<pcl::PointXYZ>::Ptr objects(new pcl::PointCloud<pcl::PointXYZ>);
  for (int i : valid) {
    const float h = n.dot(cloud.points.col(i)) + d;
    if (h > options.min_height && h < options.max_height) {
      above.push_back(i);
      const auto p = cloud.points.col(i);
      objects->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
    }
  }
  if (static_cast<int>(above.size()) < options.min_cluster_points) {
    result.status = TableTopStatus::kEmptyScene;
    result.cluster_ms = Ms(t1, Clock::now());
    return result;
  }
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
  tree->setInputCloud(objects);
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
  ec.setClusterTolerance(options.cluster_tolerance);
  ec.setMinClusterSize(options.min_cluster_points);
  ec.setMaxClusterSize(options.max_cluster_points);
  ec.setSearchMethod(tree);
  ec.setInputCloud(objects);
  std::vector<pcl::PointIndices> clusters;
  ec.extract(clusters);
  for (const pcl::PointIndices& c : clusters) {
    std::vector<int> ids;
    ids.reserve(c.indices.size());
    for (int k : c.indices) ids.push_back(above[k]);
    std::sort(ids.begin(), ids.end());
    result.clusters.push_back(std::move(ids));
  }
  std::stable_sort(result.clusters.begin(), result.clusters.end(),
                   [](const std::vector<int>& a, const std::vector<int>& b) { return a.size() > b.size(); });
  result.status = result.clusters.empty() ? TableTopStatus::kEmptyScene : TableTopStatus::kOk;
  result.cluster_ms = Ms(t1, Clock::now());
  return result;
}

}  // namespace kg
