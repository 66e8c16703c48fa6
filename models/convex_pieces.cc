#include "models/convex_pieces.h"

#include <cmath>

#include "models/convex_hull.h"
#include "runtime/common/error.h"

namespace kg {
namespace {

// Appends the cell turned to angle `theta` (points on the axis only once, when `with_axis`).
void AppendTurned(const Eigen::Matrix2Xd& cell_rz, double theta, bool with_axis,
                  std::vector<Eigen::Vector3d>* out) {
  for (Eigen::Index k = 0; k < cell_rz.cols(); ++k) {
    const double r = cell_rz(0, k);
    if (r == 0.0 && !with_axis) continue;
    out->emplace_back(r * std::cos(theta), r * std::sin(theta), cell_rz(1, k));
  }
}

TriangleMesh HullOf(const std::vector<Eigen::Vector3d>& pts) {
  Eigen::Matrix3Xd m(3, static_cast<Eigen::Index>(pts.size()));
  for (size_t k = 0; k < pts.size(); ++k) m.col(static_cast<Eigen::Index>(k)) = pts[k];
  return ConvexHull(m);
}

}  // namespace

std::vector<TriangleMesh> RevolvedCellPieces(const Eigen::Matrix2Xd& cell_rz, int num_wedges) {
  KG_CHECK_ARG(cell_rz.cols() >= 3, "a cell needs at least 3 points, got ", cell_rz.cols());
  KG_CHECK_ARG(cell_rz.allFinite() && cell_rz.row(0).minCoeff() >= 0.0,
               "cell points must be finite with r >= 0");
  KG_CHECK_ARG(num_wedges >= 3, "num_wedges must be >= 3, got ", num_wedges);
  std::vector<TriangleMesh> pieces;
  if (cell_rz.row(0).minCoeff() == 0.0) {
    std::vector<Eigen::Vector3d> pts;
    for (int j = 0; j < num_wedges; ++j)
      AppendTurned(cell_rz, 2.0 * M_PI * j / num_wedges, j == 0, &pts);
    pieces.push_back(HullOf(pts));
    return pieces;
  }
  for (int j = 0; j < num_wedges; ++j) {
    std::vector<Eigen::Vector3d> pts;
    AppendTurned(cell_rz, 2.0 * M_PI * j / num_wedges, true, &pts);
    AppendTurned(cell_rz, 2.0 * M_PI * (j + 1) / num_wedges, true, &pts);
    pieces.push_back(HullOf(pts));
  }
  return pieces;
}

std::vector<TriangleMesh> TubePieces(const TriangleMesh& mesh,
                                     const std::vector<std::vector<int>>& rings,
                                     int rings_per_piece) {
  KG_CHECK_ARG(rings.size() >= 2, "a tube needs at least 2 rings, got ", rings.size());
  KG_CHECK_ARG(rings_per_piece >= 1, "rings_per_piece must be >= 1, got ", rings_per_piece);
  std::vector<TriangleMesh> pieces;
  const int last = static_cast<int>(rings.size()) - 1;
  for (int k0 = 0; k0 < last; k0 += rings_per_piece) {
    std::vector<Eigen::Vector3d> pts;
    for (int k = k0; k <= std::min(last, k0 + rings_per_piece); ++k) {
      for (int idx : rings[k]) {
        KG_CHECK_ARG(idx >= 0 && idx < mesh.num_vertices(), "ring vertex ", idx, " out of range");
        pts.push_back(mesh.vertices.col(idx));
      }
    }
    pieces.push_back(HullOf(pts));
  }
  return pieces;
}

}  // namespace kg
