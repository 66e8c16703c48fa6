#pragma once
// The depth noise of a structured-light sensor (Kinect / Asus Xtion PRO).
//
// Model, applied per pixel by SimCamera in this order:
//  1. Lateral noise: the depth of pixel (u, v) is measured along the ray of
//     (u + du, v + dv), du, dv ~ N(0, lateral_sigma_px^2), while the point is
//     reported on the ray of (u, v). On a smooth surface this is a small depth
//     error; at a depth edge it makes the silhouette ragged, as on the real
//     sensor. Nguyen et al. 2012 measured a lateral sigma of about 0.8 px,
//     nearly independent of depth.
//  2. Axial noise (Nguyen, Izadi & Lovell 2012, "Modeling Kinect sensor noise
//     for improved 3D reconstruction and tracking", fitted for 10-60 deg):
//       sigma_z(z, theta) = axial_scale * (0.0012 + 0.0019 (z - 0.4)^2
//                                         + 0.0001 / sqrt(z) * theta^2 / (pi/2 - theta)^2)
//     metres, z the depth in metres, theta the angle between the ray and the
//     surface normal. z += N(0, sigma_z^2).
//  3. Disparity quantisation: the sensor measures disparity d = f b / z in
//     pixels (f = fx, baseline b = 0.075 m) to 1/8 pixel (Khoshelham &
//     Elberink 2012), so z is rounded to f b / (round(8 d) / 8). The depth
//     step is z^2 / (8 f b): 2.9 mm at 1 m, 11.7 mm at 2 m.
// Missing returns (grazing angle, range) are sensor limits, in SimCameraOptions.

#include <cmath>
#include <cstdint>
#include <string>

namespace kg {

struct DepthNoiseOptions {
  bool enabled = true;            // false: exact ray-cast depth (all terms off)
  double axial_scale = 1.0;       // multiplies sigma_z; 0 turns axial noise off
  double lateral_sigma_px = 0.8;  // pixels; 0 turns lateral noise off
  bool quantise = true;           // disparity quantisation on/off
  double baseline_m = 0.075;      // projector-camera baseline, metres (Xtion PRO)
  double subpixel = 0.125;        // disparity resolution, pixels (1/8)

  // False (with a reason in *error when non-null) for negative levels or a
  // non-positive baseline or subpixel step.
  bool IsValid(std::string* error) const;
};

// sigma_z above without axial_scale: depth z (metres, > 0) and incidence
// angle theta (radians, in [0, pi/2)). Metres. Inline: the camera calls it
// per pixel.
inline double AxialSigma(double z, double theta) {
  const double dz = z - 0.4;
  const double a = theta / (1.5707963267948966 - theta);
  return 0.0012 + 0.0019 * dz * dz + 0.0001 / std::sqrt(z) * a * a;
}

// K = fx b / s (fx in pixels, s = options.subpixel): depth z quantises to
// K / round(K / z).
inline double DisparityScale(double fx, const DepthNoiseOptions& options) {
  return fx * options.baseline_m / options.subpixel;
}

// The depth z (metres, > 0) after disparity quantisation, K from
// DisparityScale: K / round(K / z), ties away from zero.
inline double QuantiseDepth(double z, double disparity_scale) {
  const double steps = disparity_scale / z;  // disparity in subpixel steps
  const double rounded =
      steps < 1e15 ? static_cast<double>(static_cast<std::int64_t>(steps + 0.5)) : steps;
  return disparity_scale / rounded;
}

}  // namespace kg
