#include "grasp_db/database/grasp_set_writer.h"

#include <cstdint>

namespace kg {
namespace {

void SetRow(Eigen::MatrixXd* m, Eigen::Index i, const Eigen::Vector3d& v) {
  m->row(i) = v.transpose();
}

void SetRotation(Eigen::MatrixXd* m, Eigen::Index i, const Eigen::Matrix3d& R) {
  for (int k = 0; k < 9; ++k) (*m)(i, k) = R(k / 3, k % 3);
}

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

}  // namespace kg
