#include "grasp_db/hypotheses/finger_closing.h"

#include <algorithm>
#include <vector>

#include "runtime/common/error.h"

namespace kg {

bool PadRays::IsValid(std::string* error) const {
  if (across >= 1 && along >= 1 && inset >= 0.0 && inset < 0.5 && compliance >= 0.0) return true;
  if (error)
    *error = "pad rays need across >= 1, along >= 1, inset in [0, 0.5) and compliance >= 0";
  return false;
}

std::optional<FingerContact> CloseFinger(const ObjectRayCaster& rays, const Wsg50Geometry& gripper,
                                         const Pose& X_OG, double opening, Finger f,
                                         double max_travel, const PadRays& pad) {
  std::string why;
  KG_CHECK_ARG(pad.IsValid(&why), why);
  const Eigen::Vector3d dir_O = X_OG.linear() * Wsg50Geometry::ClosingDirection(f);
  const double x = Wsg50Geometry::PadFaceX(f, opening);
  const double w = gripper.finger_width * (1.0 - 2.0 * pad.inset);
  const double l = gripper.pad_length * (1.0 - 2.0 * pad.inset);
  std::vector<SurfaceHit> hits;
  hits.reserve(pad.across * pad.along);
  double first = max_travel;
  for (int a = 0; a < pad.across; ++a) {
    const double y = pad.across == 1 ? 0.0 : w * (static_cast<double>(a) / (pad.across - 1) - 0.5);
    for (int b = 0; b < pad.along; ++b) {
      const double z = pad.along == 1 ? 0.0 : l * (static_cast<double>(b) / (pad.along - 1) - 0.5);
      const auto hit = rays.Cast(X_OG * Eigen::Vector3d(x, y, z), dir_O, max_travel);
      if (!hit) continue;
      first = std::min(first, hit->t);
      hits.push_back(*hit);
    }
  }
  if (hits.empty()) return std::nullopt;
  FingerContact c;
  c.travel = first;
  Eigen::Vector3d p = Eigen::Vector3d::Zero(), n = Eigen::Vector3d::Zero();
  for (const SurfaceHit& h : hits) {
    if (h.t > first + pad.compliance) continue;
    p += h.p_O;
    n += h.n_O;
    ++c.patch;
  }
  c.p_O = p / c.patch;
  c.n_O = n.norm() > 1e-12 ? Eigen::Vector3d(n.normalized()) : hits.front().n_O;
  return c;
}

std::optional<ContactPair> CloseGripper(const ObjectRayCaster& rays, const Wsg50Geometry& gripper,
                                        const Pose& X_OG, double opening, const PadRays& pad) {
  const auto a = CloseFinger(rays, gripper, X_OG, opening, Finger::kA, opening, pad);
  if (!a) return std::nullopt;
  const auto b = CloseFinger(rays, gripper, X_OG, opening, Finger::kB, opening, pad);
  if (!b) return std::nullopt;
  const Eigen::Vector3d x_O = X_OG.linear().col(0);
  const double width = (b->p_O - a->p_O).dot(x_O);
  if (!(width > 0.0)) return std::nullopt;
  return ContactPair{*a, *b, width, x_O};
}

}  // namespace kg
