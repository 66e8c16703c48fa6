#include "grasp_db/hypotheses/finger_closing.h"

#include "runtime/common/error.h"

namespace kg {

bool PadRays::IsValid(std::string* error) const {
  if (across >= 1 && along >= 1 && inset >= 0.0 && inset < 0.5) return true;
  if (error) *error = "pad rays need across >= 1, along >= 1 and inset in [0, 0.5)";
  return false;
}

std::optional<FingerContact> CloseFinger(const ObjectRayCaster& rays, const Wsg50Geometry& gripper, const Pose& X_OG,
                                         double opening, Finger f, double max_travel, const PadRays& pad) {
  std::string why;
  KG_CHECK_ARG(pad.IsValid(&why), why);
  const Eigen::Vector3d dir_O = X_OG.linear() * Wsg50Geometry::ClosingDirection(f);
  const double x = Wsg50Geometry::PadFaceX(f, opening);
  const double w = gripper.finger_width * (1.0 - 2.0 * pad.inset);
  const double l = gripper.pad_length * (1.0 - 2.0 * pad.inset);
  std::optional<FingerContact> best;
  for (int a = 0; a < pad.across; ++a) {
    const double y = pad.across == 1 ? 0.0 : w * (static_cast<double>(a) / (pad.across - 1) - 0.5);
    for (int b = 0; b < pad.along; ++b) {
      const double z = pad.along == 1 ? 0.0 : l * (static_cast<double>(b) / (pad.along - 1) - 0.5);
      const Eigen::Vector3d origin_O = X_OG * Eigen::Vector3d(x, y, z);
      const auto hit = rays.Cast(origin_O, dir_O, best ? best->travel : max_travel);
      if (hit && (!best || hit->t < best->travel)) best = FingerContact{hit->p_O, hit->n_O, hit->t};
    }
  }
  return best;
}

std::optional<ContactPair> CloseGripper(const ObjectRayCaster& rays, const Wsg50Geometry& gripper, const Pose& X_OG,
                                        double opening, const PadRays& pad) {
  const auto a = CloseFinger(rays, gripper, X_OG, opening, Finger::kA, opening, pad);
  if (!a) return std::nullopt;
  const auto b = CloseFinger(rays, gripper, X_OG, opening, Finger::kB, opening, pad);
  if (!b) return std::nullopt;
  const double width = (b->p_O - a->p_O).dot(X_OG.linear().col(0));
  if (!(width > 0.0)) return std::nullopt;
  return ContactPair{*a, *b, width};
}

}  // namespace kg
