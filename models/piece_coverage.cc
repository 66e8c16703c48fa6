#include "models/piece_coverage.h"

#include <cmath>
#include <random>

#include "runtime/common/error.h"

namespace kg {
namespace {

// A convex piece as half-spaces n . x <= d, with its box for a quick reject.
struct Halfspaces {
  Eigen::Matrix3Xd normals;  // (3 x F), unit, outward
  Eigen::VectorXd offsets;   // (F)
  Eigen::AlignedBox3d box;

  explicit Halfspaces(const TriangleMesh& piece)
      : normals(3, piece.num_faces()), offsets(piece.num_faces()), box(BoundingBox(piece)) {
    for (Eigen::Index f = 0; f < piece.num_faces(); ++f) {
      normals.col(f) = piece.face_cross(f).normalized();
      offsets(f) = normals.col(f).dot(piece.corner(f, 0));
    }
  }
  bool Contains(const Eigen::Vector3d& p) const {
    if (!box.contains(p)) return false;
    return ((normals.transpose() * p) - offsets).maxCoeff() <= 0.0;
  }
};

}  // namespace

bool PieceCoverageOptions::IsValid(std::string* error) const {
  if (samples < 1) {
    *error = "samples must be >= 1";
    return false;
  }
  return true;
}

bool InsideAnyConvexPiece(const std::vector<TriangleMesh>& pieces, const Eigen::Vector3d& p) {
  for (const TriangleMesh& piece : pieces) {
    if (Halfspaces(piece).Contains(p)) return true;
  }
  return false;
}

PieceCoverage EstimatePieceCoverage(const TriangleMesh& mesh,
                                    const std::vector<TriangleMesh>& pieces,
                                    const PieceCoverageOptions& options) {
  std::string error;
  KG_CHECK_ARG(options.IsValid(&error), "invalid options: ", error);
  KG_CHECK_ARG(!mesh.empty(), "mesh has no faces");
  std::vector<Halfspaces> halfspaces;
  Eigen::AlignedBox3d box = BoundingBox(mesh);
  for (const TriangleMesh& p : pieces) {
    halfspaces.emplace_back(p);
    box.extend(halfspaces.back().box);
  }
  std::mt19937 rng(options.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::int64_t in_solid = 0, in_union = 0, union_only = 0, solid_only = 0;
  for (int i = 0; i < options.samples; ++i) {
    const Eigen::Vector3d u(unit(rng), unit(rng), unit(rng));
    const Eigen::Vector3d p = box.min() + (box.max() - box.min()).cwiseProduct(u);
    bool covered = false;
    for (const Halfspaces& h : halfspaces) {
      if (h.Contains(p)) {
        covered = true;
        break;
      }
    }
    const bool solid = IsInside(mesh, p);
    in_solid += solid;
    in_union += covered;
    union_only += covered && !solid;
    solid_only += solid && !covered;
  }
  PieceCoverage c;
  c.samples = options.samples;
  c.box_volume = box.volume();
  const double per_sample = c.box_volume / options.samples;
  c.solid_volume = per_sample * in_solid;
  c.union_volume = per_sample * in_union;
  c.union_outside_solid = per_sample * union_only;
  c.solid_uncovered = per_sample * solid_only;
  const double q = static_cast<double>(in_union) / options.samples;
  c.union_standard_error = c.box_volume * std::sqrt(q * (1.0 - q) / options.samples);
  return c;
}

bool CavitiesOpen(const TriangleMesh& mesh, const std::vector<TriangleMesh>& pieces,
                  const std::vector<Eigen::Vector3d>& probes) {
  for (const Eigen::Vector3d& p : probes) {
    if (IsInside(mesh, p) || InsideAnyConvexPiece(pieces, p)) return false;
  }
  return true;
}

}  // namespace kg
