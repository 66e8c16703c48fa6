#include "grasp_db/hypotheses/grasp_hypothesis.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "runtime/common/error.h"

namespace kg {
namespace {

constexpr int kProbes = 5;              // probe grid per face side for the hidden-face test
constexpr double kProbeOffset = 0.002;  // metres outside the face

bool FaceHidden(const std::vector<OrientedBox>& boxes, int b, int k, double sign,
                double hidden_fraction) {
  const OrientedBox& box = boxes[b];
  const int i = (k + 1) % 3, j = (k + 2) % 3;
  int inside = 0;
  for (int u = 0; u < kProbes; ++u) {
    for (int v = 0; v < kProbes; ++v) {
      Eigen::Vector3d q_B = Eigen::Vector3d::Zero();
      q_B[k] = sign * (box.half_extents[k] + kProbeOffset);
      q_B[i] = box.half_extents[i] * (1.6 * u / (kProbes - 1) - 0.8);
      q_B[j] = box.half_extents[j] * (1.6 * v / (kProbes - 1) - 0.8);
      const Eigen::Vector3d p_O = box.X_FB * q_B;
      for (int o = 0; o < static_cast<int>(boxes.size()); ++o) {
        if (o != b && boxes[o].Contains(p_O)) {
          ++inside;
          break;
        }
      }
    }
  }
  return inside >= hidden_fraction * kProbes * kProbes;
}

}  // namespace

bool HypothesisOptions::IsValid(std::string* error) const {
  auto fail = [&](const char* m) {
    if (error) *error = m;
    return false;
  };
  if (!(clearance >= 0.0)) return fail("clearance must be >= 0");
  if (!(min_clearance >= 0.0 && min_clearance <= clearance))
    return fail("min_clearance must be in [0, clearance]");
  if (depths.empty()) return fail("depths must not be empty");
  for (double d : depths) {
    if (!(d >= 0.0)) return fail("depths must be >= 0");
  }
  if (offsets < 1 || offsets % 2 == 0) return fail("offsets must be odd and >= 1");
  if (!(offset_spread >= 0.0 && offset_spread <= 1.0))
    return fail("offset_spread must be in [0, 1]");
  for (double w : rim_openings) {
    if (!(w > 0.0)) return fail("rim_openings must be positive");
  }
  if (!(hidden_fraction > 0.0 && hidden_fraction <= 1.0))
    return fail("hidden_fraction must be in (0, 1]");
  return true;
}

HypothesisSet GenerateHypotheses(const std::vector<OrientedBox>& boxes_O,
                                 const HypothesisOptions& options, double max_opening) {
  std::string why;
  KG_CHECK_ARG(options.IsValid(&why), "invalid options: ", why);
  KG_CHECK_ARG(max_opening > 0.0, "max_opening must be positive, got ", max_opening);
  HypothesisSet out;
  for (int b = 0; b < static_cast<int>(boxes_O.size()); ++b) {
    const OrientedBox& box = boxes_O[b];
    const Eigen::Matrix3d& R = box.X_FB.linear();
    const Eigen::Vector3d& h = box.half_extents;
    for (int face = 0; face < 6; ++face) {
      const int k = face / 2;
      const double sign = face % 2 == 0 ? 1.0 : -1.0;
      if (FaceHidden(boxes_O, b, k, sign, options.hidden_fraction)) {
        ++out.hidden_faces;
        continue;
      }
      ++out.exposed_faces;
      const Eigen::Vector3d approach = -sign * R.col(k);
      const Eigen::Vector3d face_centre = box.center() + sign * h[k] * R.col(k);
      for (int m : {(k + 1) % 3, (k + 2) % 3}) {
        const int other = 3 - k - m;
        const Eigen::Vector3d x = R.col(m);
        Eigen::Matrix3d R_OG;
        R_OG.col(0) = x;
        R_OG.col(1) = approach.cross(x);
        R_OG.col(2) = approach;
        double full = 2.0 * h[m] + 2.0 * options.clearance;
        if (full > max_opening && 2.0 * h[m] + 2.0 * options.min_clearance <= max_opening)
          full = max_opening;
        // (centre offset along x_G, opening, rim?) of the finger placements.
        std::vector<std::tuple<double, double, bool>> placements = {{0.0, full, false}};
        for (double w : options.rim_openings) {
          if (w >= full) continue;  // the centred placement already spans the box
          const double c = h[m] + options.clearance - 0.5 * w;
          placements.emplace_back(c, w, true);
          placements.emplace_back(-c, w, true);
        }
        for (const auto& [shift_x, opening, rim] : placements) {
          for (double depth : options.depths) {
            const double d = std::min(depth, h[k]);
            for (int o = 0; o < options.offsets; ++o) {
              const double frac =
                  options.offsets == 1 ? 0.0 : 2.0 * o / (options.offsets - 1) - 1.0;
              const double offset = frac * options.offset_spread * h[other];
              const Eigen::Vector3d p =
                  face_centre + d * approach + shift_x * x + offset * R.col(other);
              out.hypotheses.push_back({MakePose(R_OG, p), opening, b, face, rim});
              if (!rim) continue;
              for (double tilt : options.rim_tilts) {
                for (double sign_t : {1.0, -1.0}) {
                  const Eigen::Matrix3d R_tilted =
                      R_OG * AxisAngle(Eigen::Vector3d::UnitY(), sign_t * tilt);
                  out.hypotheses.push_back({MakePose(R_tilted, p), opening, b, face, rim});
                }
              }
            }
          }
        }
      }
    }
  }
  return out;
}

}  // namespace kg
