#include "runtime/grasp/grasp_set.h"

#include <algorithm>
#include <cmath>

#include "runtime/common/error.h"

namespace kg {
namespace {

bool IsRotation(const Eigen::Matrix3d& R) {
  return R.allFinite() &&
         (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-6 &&
         R.determinant() > 0.0;
}

bool IsUnit(const Eigen::Vector3d& v) { return v.allFinite() && std::abs(v.norm() - 1.0) < 1e-6; }

void ValidateGrasp(const Grasp& g, size_t i, size_t num_boxes, const GraspSetInfo& info) {
  KG_CHECK_ARG(IsRotation(g.X_OG.linear()), "grasp ", i,
               ": X_OG rotation is not orthonormal and right-handed");
  KG_CHECK_ARG(g.X_OG.translation().allFinite(), "grasp ", i, ": X_OG translation is not finite");
  KG_CHECK_ARG(std::isfinite(g.standoff) && g.standoff >= 0.0, "grasp ", i,
               ": standoff must be >= 0, got ", g.standoff);
  KG_CHECK_ARG(g.opening > 0.0 && g.opening <= info.max_opening + 1e-12, "grasp ", i, ": opening ",
               g.opening, " m outside (0, ", info.max_opening, "]");
  KG_CHECK_ARG(g.width >= 0.0 && g.width <= g.opening + 1e-9, "grasp ", i, ": width ", g.width,
               " m outside [0, opening = ", g.opening, "]");
  KG_CHECK_ARG(g.contact_a_O.allFinite() && g.contact_b_O.allFinite(), "grasp ", i,
               ": contacts not finite");
  KG_CHECK_ARG(IsUnit(g.normal_a_O) && IsUnit(g.normal_b_O), "grasp ", i,
               ": contact normals must be unit");
  KG_CHECK_ARG(g.score >= 0.0 && g.score <= 1.0, "grasp ", i, ": score ", g.score,
               " outside [0, 1]");
  KG_CHECK_ARG(g.box >= 0 && static_cast<size_t>(g.box) < num_boxes, "grasp ", i, ": box index ",
               g.box, " outside [0, ", num_boxes, ")");
  KG_CHECK_ARG(g.face >= 0 && g.face < 6, "grasp ", i, ": face ", g.face, " outside 0..5");
  KG_CHECK_ARG(std::isfinite(g.shift), "grasp ", i, ": shift is not finite");
}

}  // namespace

GraspSet::GraspSet(std::vector<Grasp> grasps, std::vector<OrientedBox> boxes_O, GraspSetInfo info)
    : grasps_(std::move(grasps)), boxes_(std::move(boxes_O)), info_(std::move(info)) {
  KG_CHECK_ARG(!info_.gripper.empty(), "info.gripper must not be empty");
  KG_CHECK_ARG(info_.max_opening > 0.0, "info.max_opening must be positive, got ",
               info_.max_opening);
  KG_CHECK_ARG(info_.friction > 0.0 && std::isfinite(info_.friction),
               "info.friction must be positive, got ", info_.friction);
  for (size_t b = 0; b < boxes_.size(); ++b) {
    KG_CHECK_ARG(IsRotation(boxes_[b].X_FB.linear()) && boxes_[b].X_FB.translation().allFinite(),
                 "box ", b, ": pose is not a rigid transform");
    KG_CHECK_ARG(boxes_[b].half_extents.allFinite() && boxes_[b].half_extents.minCoeff() >= 0.0,
                 "box ", b, ": half extents must be finite and >= 0");
  }
  for (size_t i = 0; i < grasps_.size(); ++i) ValidateGrasp(grasps_[i], i, boxes_.size(), info_);
  std::stable_sort(grasps_.begin(), grasps_.end(),
                   [](const Grasp& a, const Grasp& b) { return a.score > b.score; });
}

size_t GraspSet::CountForceClosure() const {
  return static_cast<size_t>(std::count_if(grasps_.begin(), grasps_.end(),
                                           [](const Grasp& g) { return g.force_closure; }));
}

}  // namespace kg
