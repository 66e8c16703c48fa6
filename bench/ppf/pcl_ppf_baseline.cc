#include "bench/ppf/pcl_ppf_baseline.h"

#include <pcl/console/print.h>
#include <pcl/features/ppf.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/ppf_registration.h>

#include <cmath>
#include <set>
#include <tuple>

#include "runtime/common/cpu_clock.h"

namespace kg {
namespace {

pcl::PointNormal ToPcl(const Eigen::Vector3f& p, const Eigen::Vector3f& n) {
  pcl::PointNormal q;
  q.x = p.x(), q.y = p.y(), q.z = p.z();
  q.normal_x = n.x(), q.normal_y = n.y(), q.normal_z = n.z();
  return q;
}

}  // namespace

struct PclPpfBaseline::Impl {
  PclPpfOptions options;
  double diameter = 0;
  pcl::PointCloud<pcl::PointNormal>::Ptr model{new pcl::PointCloud<pcl::PointNormal>};
  pcl::PPFHashMapSearch::Ptr hashmap;
};

PclPpfBaseline::PclPpfBaseline(const PpfModel& model, const PclPpfOptions& options)
    : impl_(std::make_unique<Impl>()) {
  impl_->options = options;
  impl_->diameter = model.diameter();
  // One surflet per voxel of the training step and normal octant (so both
  // sides of a thin wall stay), the first in model order.
  const float voxel = static_cast<float>(options.sampling_step_rel * model.diameter());
  std::set<std::tuple<int, int, int, int>> taken;
  for (Eigen::Index i = 0; i < model.num_surflets(); ++i) {
    const Eigen::Vector3f p = model.points().col(i);
    const auto cell = std::make_tuple(
        static_cast<int>(std::floor(p.x() / voxel)), static_cast<int>(std::floor(p.y() / voxel)),
        static_cast<int>(std::floor(p.z() / voxel)),
        (model.normals()(0, i) > 0) | (model.normals()(1, i) > 0) << 1 |
            (model.normals()(2, i) > 0) << 2);
    if (taken.insert(cell).second) impl_->model->push_back(ToPcl(p, model.normals().col(i)));
  }
  pcl::PointCloud<pcl::PPFSignature>::Ptr features(new pcl::PointCloud<pcl::PPFSignature>);
  pcl::PPFEstimation<pcl::PointNormal, pcl::PointNormal, pcl::PPFSignature> estimation;
  estimation.setInputCloud(impl_->model);
  estimation.setInputNormals(impl_->model);
  estimation.compute(*features);
  impl_->hashmap.reset(
      new pcl::PPFHashMapSearch(static_cast<float>(options.angle_step),
                                static_cast<float>(options.distance_step_rel * model.diameter())));
  impl_->hashmap->setInputFeatureCloud(features);
}

PclPpfBaseline::~PclPpfBaseline() = default;

std::int64_t PclPpfBaseline::stored_pairs() const {
  const auto n = static_cast<std::int64_t>(impl_->model->size());
  return n * (n - 1);
}

PoseEstimate PclPpfBaseline::Estimate(const SceneSurflets& scene) {
  PoseEstimate out;
  pcl::PointCloud<pcl::PointNormal>::Ptr target(new pcl::PointCloud<pcl::PointNormal>);
  for (int i = 0; i < scene.size(); ++i) target->push_back(ToPcl(scene.point(i), scene.normal(i)));
  const double t0 = ProcessCpuMs();
  pcl::PPFRegistration<pcl::PointNormal, pcl::PointNormal> registration;
  registration.setSceneReferencePointSamplingRate(impl_->options.reference_sampling_rate);
  registration.setPositionClusteringThreshold(
      static_cast<float>(impl_->options.cluster_translation_rel * impl_->diameter));
  registration.setRotationClusteringThreshold(static_cast<float>(impl_->options.cluster_rotation));
  registration.setSearchMethod(impl_->hashmap);
  registration.setInputSource(impl_->model);
  registration.setInputTarget(target);
  pcl::PointCloud<pcl::PointNormal> aligned;
  // align() reports every cluster with PCL_INFO on stdout; warnings and errors still show.
  const pcl::console::VERBOSITY_LEVEL verbosity = pcl::console::getVerbosityLevel();
  pcl::console::setVerbosityLevel(pcl::console::L_WARN);
  registration.align(aligned);
  pcl::console::setVerbosityLevel(verbosity);
  const double t1 = ProcessCpuMs();
  const Eigen::Matrix4f T = registration.getFinalTransformation();
  Pose X = Pose::Identity();
  X.matrix() = T.cast<double>();
  if (T.allFinite() && !T.isIdentity()) out.X_SO.push_back(X);
  out.vote_ms = t1 - t0;  // PCL votes, clusters and picks in align()
  return out;
}

}  // namespace kg
