#include "runtime/ppf/pose_clustering.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "runtime/common/error.h"

namespace kg {

bool PoseClusteringOptions::IsValid(std::string* error) const {
  std::ostringstream why;
  if (!(max_translation > 0))
    why << "max_translation must be positive, got " << max_translation;
  else if (!(max_rotation > 0) || max_rotation > M_PI)
    why << "max_rotation must be in (0, pi], got " << max_rotation;
  else if (max_clusters < 1)
    why << "max_clusters must be >= 1, got " << max_clusters;
  if (why.tellp() == 0) return true;
  if (error) *error = why.str();
  return false;
}

Pose CollapseYaw(const Pose& X_SO, const Eigen::Vector3d& hint_S) {
  return MakePose(FrameFromZ(X_SO.linear().col(2), hint_S), X_SO.translation());
}

namespace {

struct Accumulating {
  Eigen::Quaterniond q_seed;  // seed rotation (asymmetric objects)
  Eigen::Vector3d z_seed;     // seed z axis (symmetric objects)
  Eigen::Vector3d t_seed;
  double votes = 0;
  int size = 0;
  Eigen::Vector3d t_sum = Eigen::Vector3d::Zero();
  Eigen::Vector4d q_sum = Eigen::Vector4d::Zero();
  Eigen::Vector3d z_sum = Eigen::Vector3d::Zero();
};

}  // namespace

void ClusterPoses(std::vector<PoseHypothesis>& hyps, Symmetry symmetry,
                  const PoseClusteringOptions& options, std::vector<PoseCluster>* out) {
  std::string why;
  KG_CHECK_ARG(options.IsValid(&why), "options: ", why);
  KG_CHECK_ARG(out != nullptr, "out must not be null");
  out->clear();
  const bool symmetric = symmetry == Symmetry::kContinuousZ;
  if (symmetric) {
    for (PoseHypothesis& h : hyps) h.X_SO = CollapseYaw(h.X_SO);
  }
  std::stable_sort(hyps.begin(), hyps.end(), [](const PoseHypothesis& a, const PoseHypothesis& b) {
    return a.votes > b.votes;
  });
  const double t2 = options.max_translation * options.max_translation;
  const double cos_rot = std::cos(options.max_rotation);
  const double cos_half = std::cos(0.5 * options.max_rotation);
  std::vector<Accumulating> clusters;
  clusters.reserve(64);
  for (std::size_t i = 0; i < hyps.size(); ++i) {
    const Pose& X = hyps[i].X_SO;
    const Eigen::Vector3d t = X.translation();
    const Eigen::Quaterniond q(X.linear());
    const Eigen::Vector3d z = X.linear().col(2);
    Accumulating* home = nullptr;
    double q_sign = 1.0;
    for (Accumulating& c : clusters) {
      if ((t - c.t_seed).squaredNorm() > t2) continue;
      if (symmetric) {
        if (z.dot(c.z_seed) < cos_rot) continue;
      } else {
        const double dot = q.dot(c.q_seed);
        if (std::abs(dot) < cos_half) continue;
        q_sign = dot < 0 ? -1.0 : 1.0;
      }
      home = &c;
      break;
    }
    if (!home) {
      clusters.push_back(Accumulating{q, z, t});
      home = &clusters.back();
      q_sign = 1.0;
    }
    const double w = hyps[i].votes;
    home->votes += w;
    home->size += 1;
    home->t_sum += w * t;
    home->q_sum += w * q_sign * q.coeffs();
    home->z_sum += w * z;
  }
  std::stable_sort(clusters.begin(), clusters.end(),
                   [](const Accumulating& a, const Accumulating& b) { return a.votes > b.votes; });
  const std::size_t n =
      std::min<std::size_t>(clusters.size(), static_cast<std::size_t>(options.max_clusters));
  for (std::size_t k = 0; k < n; ++k) {
    const Accumulating& c = clusters[k];
    const double w = c.votes > 0 ? c.votes : 1.0;
    const Eigen::Vector3d t = c.votes > 0 ? Eigen::Vector3d(c.t_sum / w) : c.t_seed;
    Eigen::Matrix3d R;
    if (symmetric) {
      const Eigen::Vector3d z =
          c.z_sum.norm() > 1e-12 ? Eigen::Vector3d(c.z_sum.normalized()) : c.z_seed;
      R = FrameFromZ(z, Eigen::Vector3d::UnitX());
    } else {
      Eigen::Quaterniond q;
      q.coeffs() =
          c.q_sum.norm() > 1e-12 ? Eigen::Vector4d(c.q_sum.normalized()) : c.q_seed.coeffs();
      R = q.toRotationMatrix();
    }
    out->push_back(PoseCluster{MakePose(R, t), c.votes, c.size});
  }
}

}  // namespace kg
