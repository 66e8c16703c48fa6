#include "runtime/camera/depth_noise.h"

#include <cmath>

namespace kg {

bool DepthNoiseOptions::IsValid(std::string* error) const {
  auto fail = [error](const char* why) {
    if (error != nullptr) *error = why;
    return false;
  };
  if (!(axial_scale >= 0)) return fail("DepthNoiseOptions.axial_scale must be >= 0");
  if (!(lateral_sigma_px >= 0)) return fail("DepthNoiseOptions.lateral_sigma_px must be >= 0");
  if (!(baseline_m > 0)) return fail("DepthNoiseOptions.baseline_m must be > 0");
  if (!(subpixel > 0)) return fail("DepthNoiseOptions.subpixel must be > 0");
  return true;
}

double AxialSigma(double z, double theta) {
  constexpr double kHalfPi = 1.5707963267948966;
  const double dz = z - 0.4;
  const double a = theta / (kHalfPi - theta);
  return 0.0012 + 0.0019 * dz * dz + 0.0001 / std::sqrt(z) * a * a;
}

double QuantiseDepth(double z, double fx, const DepthNoiseOptions& options) {
  const double fb = fx * options.baseline_m;
  const double steps = std::round(fb / (z * options.subpixel));
  return fb / (steps * options.subpixel);
}

}  // namespace kg
