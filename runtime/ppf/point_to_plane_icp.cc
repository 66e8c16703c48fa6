#include "runtime/ppf/point_to_plane_icp.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "runtime/common/error.h"

namespace kg {

bool IcpOptions::IsValid(std::string* error) const {
  std::ostringstream why;
  if (max_iterations < 1)
    why << "max_iterations must be >= 1, got " << max_iterations;
  else if (!(initial_distance > 0))
    why << "initial_distance must be positive, got " << initial_distance;
  else if (!(final_distance > 0) || final_distance > initial_distance)
    why << "final_distance must be in (0, initial_distance], got " << final_distance;
  else if (min_normal_cos < -1 || min_normal_cos > 1)
    why << "min_normal_cos must be in [-1, 1], got " << min_normal_cos;
  else if (!(noise_gate_sigmas >= 0))
    why << "noise_gate_sigmas must be >= 0, got " << noise_gate_sigmas;
  else if (!(min_step > 0))
    why << "min_step must be positive, got " << min_step;
  else if (min_correspondences < 6)
    why << "min_correspondences must be >= 6, got " << min_correspondences;
  if (why.tellp() == 0) return true;
  if (error) *error = why.str();
  return false;
}

IcpResult RefinePose(const PpfModel& model, const Eigen::Matrix3Xf& p_S,
                     const Eigen::Matrix3Xf& n_S, const Pose& X_SO, const IcpOptions& options) {
  std::string why;
  KG_CHECK_ARG(options.IsValid(&why), "options: ", why);
  KG_CHECK_ARG(p_S.cols() == n_S.cols(), "p_S and n_S must have the same number of columns (",
               p_S.cols(), " vs ", n_S.cols(), ")");
  IcpResult result;
  result.X_SO = X_SO;
  Pose X_OS = X_SO.inverse();
  const KdTree3f& tree = model.refine_tree();
  const Eigen::Matrix3Xf& q_O = model.refine_points();
  const Eigen::Matrix3Xf& m_O = model.refine_normals();
  const double shrink = options.max_iterations > 1
                            ? std::pow(options.final_distance / options.initial_distance,
                                       1.0 / (options.max_iterations - 1))
                            : 1.0;
  double gate = options.initial_distance;
  const float min_cos = static_cast<float>(options.min_normal_cos);
  for (int it = 0; it < options.max_iterations; ++it) {
    const Eigen::Matrix3f R = X_OS.linear().cast<float>();
    const Eigen::Vector3f t = X_OS.translation().cast<float>();
    const float gate2 = static_cast<float>(gate * gate);
    Eigen::Matrix<double, 6, 6> H = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
    int count = 0;
    double sum_r2 = 0;
    for (Eigen::Index i = 0; i < p_S.cols(); ++i) {
      const Eigen::Vector3f p = R * p_S.col(i) + t;
      float d2 = 0;
      const int j = tree.NearestCompatible(p, R * n_S.col(i), min_cos, gate2, &d2);
      if (j < 0) continue;
      const Eigen::Vector3f n = m_O.col(j);
      const double r = n.dot(p - q_O.col(j));
      const double u = r / gate;
      if (std::abs(u) >= 1.0) continue;
      const double w = (1 - u * u) * (1 - u * u);
      Eigen::Matrix<double, 6, 1> J;
      J.head<3>() = p.cast<double>().cross(n.cast<double>());
      J.tail<3>() = n.cast<double>();
      H.noalias() += w * J * J.transpose();
      b.noalias() += w * r * J;
      ++count;
      sum_r2 += r * r;
    }
    result.iterations = it + 1;
    result.correspondences = count;
    if (count < options.min_correspondences) {
      result.failed = true;
      result.X_SO = X_SO;
      return result;
    }
    result.rmse = std::sqrt(sum_r2 / count);
    const Eigen::Matrix<double, 6, 1> delta = -H.ldlt().solve(b);
    if (!delta.allFinite()) {
      result.failed = true;
      result.X_SO = X_SO;
      return result;
    }
    const Eigen::Vector3d omega = delta.head<3>();
    const double angle = omega.norm();
    Pose step = Pose::Identity();
    if (angle > 0) step.linear() = Eigen::AngleAxisd(angle, omega / angle).toRotationMatrix();
    step.translation() = delta.tail<3>();
    X_OS = step * X_OS;
    // The gate shrinks on schedule but not below noise_gate_sigmas x the
    // residuals: a gate narrower than the depth noise keeps only the points
    // that happen to lie on one side of the surface and biases the pose.
    // (For Gaussian residuals truncated at 3 sigma their RMS is 0.99 sigma,
    // so the gate settles near 3 sigma.)
    gate =
        std::max({options.final_distance, gate * shrink, options.noise_gate_sigmas * result.rmse});
    if (angle + delta.tail<3>().norm() < options.min_step) {
      result.converged = true;
      break;
    }
  }
  result.X_SO = X_OS.inverse();
  return result;
}

}  // namespace kg
