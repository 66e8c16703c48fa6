#include "learn/bundle_compiler/piece_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "learn/bundle_compiler/face_grid.h"
#include "learn/bundle_compiler/parallel_for.h"
#include "learn/bundle_compiler/surface_queries.h"
#include "runtime/common/error.h"

namespace kg {
namespace {

// Face planes of a closed convex mesh: inside when every n . p <= d.
struct ConvexPlanes {
  Eigen::Matrix3Xd normals;  // (3 x F), unit, outward
  Eigen::VectorXd offsets;   // (F)
  Eigen::AlignedBox3d box;

  explicit ConvexPlanes(const TriangleMesh& piece) : box(BoundingBox(piece)) {
    normals.resize(3, piece.num_faces());
    offsets.resize(piece.num_faces());
    Eigen::Index k = 0;
    for (Eigen::Index f = 0; f < piece.num_faces(); ++f) {
      const Eigen::Vector3d c = piece.face_cross(f);
      if (c.norm() <= 1e-18) continue;
      normals.col(k) = c.normalized();
      offsets(k) = normals.col(k).dot(piece.corner(f, 0));
      ++k;
    }
    normals.conservativeResize(3, k);
    offsets.conservativeResize(k);
  }
  bool Contains(const Eigen::Vector3d& p, double eps) const {
    if (box.exteriorDistance(p) > eps) return false;
    return ((normals.transpose() * p - offsets).array() <= eps).all();
  }
};

}  // namespace

bool PieceFitOptions::IsValid(std::string* error) const {
  auto fail = [&](const char* why) {
    if (error) *error = why;
    return false;
  };
  if (surface_samples < 1) return fail("surface_samples must be >= 1");
  if (points_per_piece < 1) return fail("points_per_piece must be >= 1");
  if (!(fine_spacing > 0 && fine_spacing <= face_spacing))
    return fail("need 0 < fine_spacing <= face_spacing");
  if (threads < 0) return fail("threads must be >= 0");
  return true;
}

bool BoundsSolid(const TriangleMesh& mesh) {
  const MeshTopology t = AnalyzeTopology(mesh);
  return t.boundary_edges == 0 && t.misoriented_edges == 0;
}

PieceFit MeasurePieceFit(const TriangleMesh& object, const std::vector<TriangleMesh>& pieces,
                         const PieceFitOptions& options) {
  std::string why;
  KG_CHECK_ARG(options.IsValid(&why), "options: ", why);
  KG_CHECK_ARG(!pieces.empty(), "pieces: none");
  PieceFit fit;
  fit.pieces = static_cast<int>(pieces.size());
  fit.closed = BoundsSolid(object);
  std::mt19937 rng(options.seed);

  // Coverage: object surface samples against the union of the pieces.
  std::vector<ConvexPlanes> planes;
  planes.reserve(pieces.size());
  for (const TriangleMesh& piece : pieces) planes.emplace_back(piece);
  const SurfaceQueries piece_surfaces(Merge(pieces));
  const double eps = 1e-9;  // metres: a point on a piece's face is in it
  const Surflets samples = SampleSurface(object, options.surface_samples, rng);
  std::vector<double> gaps(samples.size(), 0.0);
  const int threads = options.threads > 0 ? options.threads : DefaultBuildThreads();
  constexpr int kChunk = 1024;
  ParallelFor(static_cast<int>((samples.size() + kChunk - 1) / kChunk), threads, [&](int chunk) {
    const Eigen::Index end =
        std::min<Eigen::Index>(samples.size(), (chunk + 1) * Eigen::Index{kChunk});
    for (Eigen::Index i = chunk * Eigen::Index{kChunk}; i < end; ++i) {
      const Eigen::Vector3d p = samples.points.col(i);
      const bool covered = std::any_of(planes.begin(), planes.end(),
                                       [&](const ConvexPlanes& c) { return c.Contains(p, eps); });
      if (!covered) gaps[i] = piece_surfaces.Distance(p);
    }
  });
  fit.surface_samples = static_cast<int>(gaps.size());
  std::sort(gaps.begin(), gaps.end());
  fit.coverage_max = gaps.back();
  fit.coverage_p99 = gaps[static_cast<size_t>(0.99 * (gaps.size() - 1))];

  // Phantom: points of each piece (vertices, faces, volume) against the object.
  const SurfaceQueries surface(object);
  std::vector<double> worst(pieces.size(), 0.0), bound(pieces.size(), 0.0);
  std::vector<int> tested(pieces.size(), 0);
  auto outside = [&](const Eigen::Vector3d& p) {
    return fit.closed ? surface.OutsideDistance(p) : surface.Distance(p);
  };
  auto signed_outside = [&](const Eigen::Vector3d& p) {
    return fit.closed ? surface.SignedDistance(p) : surface.Distance(p);
  };
  constexpr double kRefineAbove = 0.0015;  // metres
  ParallelFor(static_cast<int>(pieces.size()), threads, [&](int k) {
    const TriangleMesh& piece = pieces[k];
    std::mt19937 piece_rng(options.seed + 7919u * static_cast<std::uint32_t>(k + 1));
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const Eigen::Vector3d centroid = piece.vertices.rowwise().mean();
    const Surflets on = SampleSurface(piece, options.points_per_piece, piece_rng);
    std::vector<Eigen::Vector3d> points;
    points.reserve(piece.num_vertices() + 2 * on.size());
    for (Eigen::Index v = 0; v < piece.num_vertices(); ++v) points.push_back(piece.vertices.col(v));
    for (Eigen::Index i = 0; i < on.size(); ++i) {
      points.push_back(on.points.col(i));
      // Uniform in the volume for a piece star-shaped about its centroid.
      points.push_back(centroid + std::cbrt(unit(piece_rng)) * (on.points.col(i) - centroid));
    }
    for (const Eigen::Vector3d& p : points) worst[k] = std::max(worst[k], outside(p));
    const FaceMax faces =
        LipschitzFaceMax(piece, signed_outside, options.face_spacing, options.fine_spacing,
                         kRefineAbove, std::numeric_limits<double>::infinity());
    worst[k] = std::max(worst[k], faces.found);
    bound[k] = std::max(worst[k], faces.bound);
    tested[k] = static_cast<int>(points.size()) + faces.points;
  });
  for (size_t k = 0; k < pieces.size(); ++k) {
    fit.piece_points += tested[k];
    fit.phantom_bound = std::max(fit.phantom_bound, bound[k]);
    if (worst[k] <= fit.phantom_max) continue;
    fit.phantom_max = worst[k];
    fit.phantom_worst_piece = static_cast<int>(k);
  }
  return fit;
}

}  // namespace kg
