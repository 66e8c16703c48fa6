#include "sim/camera/depth_noise.h"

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

}  // namespace kg
