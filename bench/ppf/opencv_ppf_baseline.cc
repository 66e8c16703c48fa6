#include "bench/ppf/opencv_ppf_baseline.h"

#include <algorithm>
#include <opencv2/core.hpp>
#include <opencv2/surface_matching.hpp>
#include <opencv2/surface_matching/ppf_helpers.hpp>

#include "runtime/common/cpu_clock.h"

namespace kg {
namespace {

cv::Mat ToMat(const Eigen::Matrix3Xf& p, const Eigen::Matrix3Xf& n) {
  cv::Mat m(static_cast<int>(p.cols()), 6, CV_32F);
  for (int i = 0; i < m.rows; ++i) {
    float* row = m.ptr<float>(i);
    for (int k = 0; k < 3; ++k) row[k] = p(k, i), row[3 + k] = n(k, i);
  }
  return m;
}

Pose ToPose(const cv::Matx44d& T) {
  Pose X = Pose::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) X.linear()(r, c) = T(r, c);
    X.translation()[r] = T(r, 3);
  }
  return X;
}

}  // namespace

struct OpenCvPpfBaseline::Impl {
  OpenCvPpfOptions options;
  cv::ppf_match_3d::PPF3DDetector detector;
  cv::Mat model;
  std::int64_t pairs = 0;
  Impl(const OpenCvPpfOptions& o)
      : options(o), detector(o.sampling_step_rel, o.distance_step_rel, o.num_angles) {}
};

OpenCvPpfBaseline::OpenCvPpfBaseline(const PpfModel& model, const OpenCvPpfOptions& options)
    : impl_(std::make_unique<Impl>(options)) {
  cv::setNumThreads(1);
  impl_->model = ToMat(model.refine_points(), model.refine_normals());
  impl_->detector.trainModel(impl_->model);
  // The bounding box as trainModel computes it (computeBboxStd, not exported).
  const Eigen::Vector3f lo = model.refine_points().rowwise().minCoeff(),
                        hi = model.refine_points().rowwise().maxCoeff();
  cv::Vec2f xr(lo.x(), hi.x()), yr(lo.y(), hi.y()), zr(lo.z(), hi.z());
  const cv::Mat sampled = cv::ppf_match_3d::samplePCByQuantization(
      impl_->model, xr, yr, zr, static_cast<float>(options.sampling_step_rel), 0);
  impl_->pairs = static_cast<std::int64_t>(sampled.rows) * (sampled.rows - 1);
}

std::int64_t OpenCvPpfBaseline::stored_pairs() const { return impl_->pairs; }

OpenCvPpfBaseline::~OpenCvPpfBaseline() = default;

PoseEstimate OpenCvPpfBaseline::Estimate(const SceneSurflets& scene) {
  PoseEstimate out;
  Eigen::Matrix3Xf p(3, scene.size()), n(3, scene.size());
  for (int i = 0; i < scene.size(); ++i) p.col(i) = scene.point(i), n.col(i) = scene.normal(i);
  const cv::Mat s = ToMat(p, n);
  const double t0 = ProcessCpuMs();
  std::vector<cv::ppf_match_3d::Pose3DPtr> results;
  impl_->detector.match(s, results, impl_->options.reference_fraction,
                        impl_->options.scene_distance_rel);
  const double t1 = ProcessCpuMs();
  const std::size_t k = std::min<std::size_t>(results.size(), impl_->options.icp_poses);
  std::vector<cv::ppf_match_3d::Pose3DPtr> best(results.begin(), results.begin() + k);
  if (!best.empty() && impl_->options.icp_iterations > 0) {
    cv::ppf_match_3d::ICP icp(impl_->options.icp_iterations, 0.005f, 2.5f, 8);
    icp.registerModelToScene(impl_->model, s, best);
    std::stable_sort(best.begin(), best.end(),
                     [](const auto& a, const auto& b) { return a->residual < b->residual; });
  }
  const double t2 = ProcessCpuMs();
  for (const auto& r : best) out.X_SO.push_back(ToPose(r->pose));
  out.vote_ms = t1 - t0;  // OpenCV's match() votes and clusters together
  out.refine_ms = t2 - t1;
  return out;
}

}  // namespace kg
