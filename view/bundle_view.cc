#include "view/bundle_view.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdio>

#include "runtime/bundle/bundle_reader.h"
#include "runtime/bundle/bundle_sections.h"
#include "runtime/bundle/mesh_section.h"
#include "runtime/common/error.h"
#include "runtime/grasp/grasp_set_io.h"
#include "runtime/ppf/ppf_model_io.h"

namespace kg::view {
namespace {

const Rgb kMeshColor{0.62, 0.64, 0.68};
const Rgb kBoxColor{0.15, 0.35, 0.85};
const Rgb kAxisColor{0.85, 0.1, 0.1};

std::string Fixed(double v, int digits) {
  char text[64];
  std::snprintf(text, sizeof(text), "%.*f", digits, v);
  return text;
}

// Smallest and largest corner of the points (3 x N), N > 0.
std::pair<Eigen::Vector3d, Eigen::Vector3d> Bounds(const Eigen::Matrix3Xd& p) {
  return {p.rowwise().minCoeff(), p.rowwise().maxCoeff()};
}

}  // namespace

bool BundleViewOptions::IsValid(std::string* error) const {
  if (shown_grasps < 0) {
    *error = "shown_grasps must be >= 0, got " + std::to_string(shown_grasps);
    return false;
  }
  if (max_grasps < 0) {
    *error = "max_grasps must be >= 0, got " + std::to_string(max_grasps);
    return false;
  }
  return true;
}

BundleView ViewBundle(const std::filesystem::path& bundle, const BundleViewOptions& options) {
  std::string error;
  KG_CHECK_ARG(options.IsValid(&error), error);
  const BundleReader reader(bundle);
  const BundleMeta& meta = reader.meta();
  const bool has_collision = reader.HasSection(kCollisionSection);
  const bool has_grasps = reader.HasSection(kGraspSection);
  const bool has_ppf = reader.HasSection(kPpfSection);
  if (!has_collision && !has_grasps && !has_ppf) {
    throw InputError(bundle.string() +
                     ": nothing to draw: the bundle has no collision, grasps or ppf section");
  }
  BundleView out;
  out.object = meta.name;
  ViewPage& page = out.page;
  page = ViewPage("kgrasp view: " + meta.name);
  page.AddInfo("bundle", bundle.filename().string());
  page.AddInfo("symmetry", std::string(ToString(meta.symmetry)));

  // Extent of the object, for the axis and the labels.
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(-0.05), hi = Eigen::Vector3d::Constant(0.05);
  if (has_collision) {
    const CollisionGeometry geometry = ReadCollisionGeometry(reader.Section(kCollisionSection));
    std::tie(lo, hi) = Bounds(geometry.mesh.vertices);
    out.triangles = static_cast<int>(geometry.mesh.num_faces());
    out.pieces = static_cast<int>(geometry.convex_pieces.size());
    page.BeginGroup("mesh (" + std::to_string(out.triangles) + " triangles)");
    page.AddMesh(geometry.mesh, Pose::Identity(), kMeshColor);
    page.BeginGroup("convex pieces (" + std::to_string(out.pieces) + ")", false);
    for (std::size_t i = 0; i < geometry.convex_pieces.size(); ++i) {
      page.AddMesh(geometry.convex_pieces[i], Pose::Identity(), PaletteColor(static_cast<int>(i)),
                   0.55, true);
    }
    page.AddInfo("mesh", std::to_string(out.triangles) + " triangles, " +
                             std::to_string(geometry.mesh.num_vertices()) + " vertices");
    page.AddInfo("collision", std::to_string(out.pieces) + " convex pieces");
  } else if (has_ppf) {
    const PpfModelData ppf = ReadPpfModelData(reader.Section(kPpfSection));
    const Eigen::Matrix3Xd points = ppf.refine_points.cast<double>();
    if (points.cols() > 0) std::tie(lo, hi) = Bounds(points);
    page.BeginGroup("PPF model surface samples (" + std::to_string(points.cols()) + ")");
    page.AddPoints(ppf.refine_points, Eigen::Matrix3Xf(3, 0), kMeshColor,
                   std::max(0.004 * ppf.diameter, 1e-4));
    page.AddInfo("detection only", "no collision section: the PPF model's samples are drawn");
  }
  const double size = (hi - lo).norm();

  if (has_grasps) {
    const GraspSet set = ReadGraspSet(reader.Section(kGraspSection));
    const std::size_t n =
        options.max_grasps > 0 ? std::min<std::size_t>(set.size(), options.max_grasps) : set.size();
    const std::vector<Grasp> grasps(set.grasps().begin(), set.grasps().begin() + n);
    out.grasps = static_cast<int>(n);
    out.boxes = static_cast<int>(set.boxes().size());
    page.BeginGroup("BADGr boxes (" + std::to_string(out.boxes) + ")", false);
    page.AddBoxes(set.boxes(), Pose::Identity(), kBoxColor, 0.8);
    page.BeginGroup("grasps (" + std::to_string(n) + " of " + std::to_string(set.size()) + ")");
    Wsg50Geometry gripper;
    gripper.max_opening = set.info().max_opening;
    page.AddGrasps(grasps, Pose::Identity(), gripper, options.shown_grasps);
    page.AddInfo("grasps", std::to_string(set.size()) + " (" +
                               std::to_string(set.CountForceClosure()) + " force closure), " +
                               std::to_string(out.boxes) + " BADGr boxes");
    if (!set.empty()) {
      page.AddInfo("scores", Fixed(set[0].score, 3) + " best, " +
                                 Fixed(set[set.size() - 1].score, 3) + " worst (" +
                                 set.info().score_kind + ")");
    }
  } else {
    page.AddInfo("grasps", "none (detection-only bundle)");
  }

  if (meta.symmetry == Symmetry::kContinuousZ) {
    page.BeginGroup("symmetry axis (object z)");
    const double margin = 0.15 * size;
    Eigen::Matrix3Xd axis(3, 2);
    axis.col(0) = Eigen::Vector3d(0, 0, lo.z() - margin);
    axis.col(1) = Eigen::Vector3d(0, 0, hi.z() + margin);
    page.AddPolyline(axis, kAxisColor, true);
    page.AddArrow(Eigen::Vector3d(0, 0, hi.z()), Eigen::Vector3d::UnitZ(), margin, kAxisColor);
  }
  page.BeginGroup("object frame O");
  const double l = 0.25 * size;
  page.AddArrow(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), l, {0.85, 0.1, 0.1});
  page.AddArrow(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitY(), l, {0.1, 0.6, 0.1});
  page.AddArrow(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), l, {0.1, 0.2, 0.85});
  page.AddLabel(Eigen::Vector3d(0, 0, hi.z() + 0.2 * size), meta.name, {0.1, 0.1, 0.1});
  page.SetSubtitle("object frame O, metres; x red, y green, z blue");
  return out;
}

}  // namespace kg::view
