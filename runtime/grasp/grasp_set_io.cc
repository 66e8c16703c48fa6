#include "runtime/grasp/grasp_set_io.h"

#include <cstdint>

#include "runtime/common/error.h"

namespace kg {
namespace {

void SetRow(Eigen::MatrixXd* m, Eigen::Index i, const Eigen::Vector3d& v) {
  m->row(i) = v.transpose();
}

void SetRotation(Eigen::MatrixXd* m, Eigen::Index i, const Eigen::Matrix3d& R) {
  for (int k = 0; k < 9; ++k) (*m)(i, k) = R(k / 3, k % 3);
}

Eigen::Vector3d Row3(const Eigen::MatrixXd& m, Eigen::Index i) { return m.row(i).transpose(); }

}  // namespace

void WriteGraspSet(h5::Group& s, const GraspSet& set) {
  const GraspSetInfo& info = set.info();
  s.SetAttr("gripper", info.gripper);
  s.SetAttr("max_opening", info.max_opening);
  s.SetAttr("friction", info.friction);
  s.SetAttr("score_kind", info.score_kind);
  s.SetAttr("count", static_cast<std::int64_t>(set.size()));

  const Eigen::Index nb = static_cast<Eigen::Index>(set.boxes().size());
  Eigen::MatrixXd bc(nb, 3), br(nb, 9), bh(nb, 3);
  for (Eigen::Index b = 0; b < nb; ++b) {
    const OrientedBox& box = set.boxes()[b];
    SetRow(&bc, b, box.center());
    SetRotation(&br, b, box.X_FB.linear());
    SetRow(&bh, b, box.half_extents);
  }
  s.WriteMatrix<double>("box_center", bc);
  s.WriteMatrix<double>("box_rotation", br);
  s.WriteMatrix<double>("box_half_extent", bh);

  const Eigen::Index n = static_cast<Eigen::Index>(set.size());
  Eigen::MatrixXd p(n, 3), r(n, 9), approach(n, 3), ca(n, 3), cb(n, 3), na(n, 3), nbm(n, 3);
  std::vector<double> standoff(n), opening(n), width(n), score(n), shift(n);
  std::vector<std::uint8_t> fc(n);
  std::vector<std::int32_t> box(n), face(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Grasp& g = set[i];
    SetRow(&p, i, g.X_OG.translation());
    SetRotation(&r, i, g.X_OG.linear());
    SetRow(&approach, i, g.approach_O());
    SetRow(&ca, i, g.contact_a_O);
    SetRow(&cb, i, g.contact_b_O);
    SetRow(&na, i, g.normal_a_O);
    SetRow(&nbm, i, g.normal_b_O);
    standoff[i] = g.standoff;
    opening[i] = g.opening;
    width[i] = g.width;
    score[i] = g.score;
    shift[i] = g.shift;
    fc[i] = g.force_closure ? 1 : 0;
    box[i] = g.box;
    face[i] = g.face;
  }
  s.WriteMatrix<double>("p_OG", p);
  s.WriteMatrix<double>("R_OG", r);
  s.WriteMatrix<double>("approach", approach);
  s.WriteVector<double>("standoff", standoff);
  s.WriteVector<double>("opening", opening);
  s.WriteVector<double>("width", width);
  s.WriteMatrix<double>("contact_a", ca);
  s.WriteMatrix<double>("contact_b", cb);
  s.WriteMatrix<double>("normal_a", na);
  s.WriteMatrix<double>("normal_b", nbm);
  s.WriteVector<double>("score", score);
  s.WriteVector<std::uint8_t>("force_closure", fc);
  s.WriteVector<std::int32_t>("box", box);
  s.WriteVector<std::int32_t>("face", face);
  s.WriteVector<double>("shift", shift);
}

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
