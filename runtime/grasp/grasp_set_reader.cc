#include "runtime/grasp/grasp_set_reader.h"

#include <cstdint>

#include "runtime/common/error.h"

namespace kg {
namespace {

Eigen::Vector3d Row3(const Eigen::MatrixXd& m, Eigen::Index i) { return m.row(i).transpose(); }

}  // namespace

GraspSet ReadGraspSet(const h5::Group& s) {
  GraspSetInfo info;
  info.gripper = s.GetString("gripper");
  if (info.gripper != "wsg50") {
    throw InputError(s.Where() + ": unknown gripper '" + info.gripper + "' (expected wsg50)");
  }
  info.max_opening = s.GetDouble("max_opening");
  info.friction = s.GetDouble("friction");
  info.score_kind = s.GetString("score_kind");
  const std::int64_t n = s.GetInt("count");
  if (n < 0) throw InputError(s.Where() + ": negative count " + std::to_string(n));

  const Eigen::MatrixXd box_c = s.ReadMatrix<double>("box_center", -1, 3);
  const Eigen::Index nb = box_c.rows();
  const Eigen::MatrixXd box_r = s.ReadMatrix<double>("box_rotation", nb, 9);
  const Eigen::MatrixXd box_h = s.ReadMatrix<double>("box_half_extent", nb, 3);
  std::vector<OrientedBox> boxes(nb);
  for (Eigen::Index b = 0; b < nb; ++b) {
    Eigen::Matrix3d R;
    for (int k = 0; k < 9; ++k) R(k / 3, k % 3) = box_r(b, k);
    boxes[b].X_FB = MakePose(R, Row3(box_c, b));
    boxes[b].half_extents = Row3(box_h, b);
  }

  const Eigen::MatrixXd p = s.ReadMatrix<double>("p_OG", n, 3);
  const Eigen::MatrixXd r = s.ReadMatrix<double>("R_OG", n, 9);
  const Eigen::MatrixXd approach = s.ReadMatrix<double>("approach", n, 3);
  const auto standoff = s.ReadVector<double>("standoff", n);
  const auto opening = s.ReadVector<double>("opening", n);
  const auto width = s.ReadVector<double>("width", n);
  const Eigen::MatrixXd ca = s.ReadMatrix<double>("contact_a", n, 3);
  const Eigen::MatrixXd cb = s.ReadMatrix<double>("contact_b", n, 3);
  const Eigen::MatrixXd na = s.ReadMatrix<double>("normal_a", n, 3);
  const Eigen::MatrixXd nbm = s.ReadMatrix<double>("normal_b", n, 3);
  const auto score = s.ReadVector<double>("score", n);
  const auto fc = s.ReadVector<std::uint8_t>("force_closure", n);
  const auto box = s.ReadVector<std::int32_t>("box", n);
  const auto face = s.ReadVector<std::int32_t>("face", n);
  const auto shift = s.ReadVector<double>("shift", n);

  std::vector<Grasp> grasps(n);
  for (std::int64_t i = 0; i < n; ++i) {
    Grasp& g = grasps[i];
    Eigen::Matrix3d R;
    for (int k = 0; k < 9; ++k) R(k / 3, k % 3) = r(i, k);
    g.X_OG = MakePose(R, Row3(p, i));
    if ((Row3(approach, i) - R.col(2)).norm() > 1e-6) {
      throw InputError(s.Where("approach") + ": row " + std::to_string(i) +
                       " disagrees with column 2 of R_OG");
    }
    if (i > 0 && score[i] > score[i - 1]) {
      throw InputError(s.Where("score") + ": not sorted best first at row " + std::to_string(i));
    }
    if (fc[i] > 1)
      throw InputError(s.Where("force_closure") + ": row " + std::to_string(i) + " is not 0 or 1");
    g.standoff = standoff[i];
    g.opening = opening[i];
    g.width = width[i];
    g.contact_a_O = Row3(ca, i);
    g.contact_b_O = Row3(cb, i);
    g.normal_a_O = Row3(na, i);
    g.normal_b_O = Row3(nbm, i);
    g.score = score[i];
    g.force_closure = fc[i] == 1;
    g.box = box[i];
    g.face = face[i];
    g.shift = shift[i];
  }
  try {
    return GraspSet(std::move(grasps), std::move(boxes), std::move(info));
  } catch (const ArgumentError& e) {
    throw InputError(s.Where() + ": " + e.what());
  }
}

}  // namespace kg
