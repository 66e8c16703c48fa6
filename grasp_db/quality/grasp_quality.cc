#include "grasp_db/quality/grasp_quality.h"

#include <sstream>

#include "runtime/common/error.h"

namespace kg {

bool GraspQualityOptions::IsValid(std::string* error) const {
  auto fail = [&](const char* m) {
    if (error) *error = m;
    return false;
  };
  if (!(friction > 0.0)) return fail("friction must be positive");
  if (noise_samples < 0) return fail("noise_samples must be >= 0");
  if (!(sigma_position >= 0.0) || !(sigma_angle >= 0.0)) return fail("noise sigmas must be >= 0");
  return pad.IsValid(error);
}

GraspQuality EvaluateGrasp(const ObjectRayCaster& rays, const Wsg50Geometry& gripper,
                           const Pose& X_OG, double opening, const GraspQualityOptions& options,
                           std::mt19937& rng) {
  std::string why;
  KG_CHECK_ARG(options.IsValid(&why), "invalid options: ", why);
  GraspQuality q;
  q.contacts = CloseGripper(rays, gripper, X_OG, opening, options.pad);
  if (!q.contacts) return q;
  q.nominal = TestAntipodal(*q.contacts, options.friction);
  double sum = q.nominal.quality();
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int s = 0; s < options.noise_samples; ++s) {
    const Eigen::Vector3d dp(normal(rng), normal(rng), normal(rng));
    const Eigen::Vector3d axis(normal(rng), normal(rng), normal(rng));
    const double angle = options.sigma_angle * normal(rng);
    Pose noise = Translation(options.sigma_position * dp);
    if (axis.norm() > 1e-12) noise.linear() = AxisAngle(axis, angle);
    const auto c = CloseGripper(rays, gripper, X_OG * noise, opening, options.pad);
    if (c) sum += TestAntipodal(*c, options.friction).quality();
  }
  q.score = sum / (1 + options.noise_samples);
  return q;
}

std::string ScoreDescription(const GraspQualityOptions& o) {
  std::ostringstream s;
  s << "mean antipodal quality 1 - max cone angle / atan(mu), mu = " << o.friction
    << ", over the nominal pose and " << o.noise_samples << " poses with " << o.sigma_position
    << " m / " << o.sigma_angle << " rad Gaussian noise";
  return s.str();
}

}  // namespace kg
