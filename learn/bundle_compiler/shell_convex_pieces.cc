#include "learn/bundle_compiler/shell_convex_pieces.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <unordered_map>

#include "learn/bundle_compiler/face_grid.h"
#include "learn/bundle_compiler/parallel_for.h"
#include "learn/bundle_compiler/piece_fit.h"
#include "learn/bundle_compiler/surface_queries.h"
#include "runtime/common/error.h"

namespace kg {
namespace {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;

// The convex hull of `pts` ((3 x n), metres) by CGAL's quickhull, as a
// closed outward triangle mesh; empty when the points are coplanar.
TriangleMesh Hull(const Eigen::Matrix3Xd& pts) {
  if (pts.cols() < 4) return {};
  // Coplanar (or collinear, or repeated) points have no volume: the spread
  // across their flattest principal direction is (nearly) zero.
  const Eigen::Matrix3Xd centred = pts.colwise() - pts.rowwise().mean();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(centred * centred.transpose());
  const double flat = eig.eigenvalues()(0), wide = eig.eigenvalues()(2);
  if (!(flat > 1e-12 * wide) || !(wide > 0)) return {};
  std::vector<Epick::Point_3> in;
  in.reserve(pts.cols());
  for (Eigen::Index i = 0; i < pts.cols(); ++i) in.emplace_back(pts(0, i), pts(1, i), pts(2, i));
  CGAL::Surface_mesh<Epick::Point_3> hull;
  CGAL::convex_hull_3(in.begin(), in.end(), hull);
  if (hull.number_of_faces() < 4) return {};
  TriangleMesh out;
  out.vertices.resize(3, hull.number_of_vertices());
  std::vector<int> index(hull.number_of_vertices(), -1);
  int next = 0;
  for (auto v : hull.vertices()) {
    const Epick::Point_3& q = hull.point(v);
    index[v.idx()] = next;
    out.vertices.col(next++) = Eigen::Vector3d(q.x(), q.y(), q.z());
  }
  out.faces.resize(3, hull.number_of_faces());
  int f = 0;
  for (auto face : hull.faces()) {
    int k = 0;
    for (auto v : CGAL::vertices_around_face(hull.halfedge(face), hull))
      out.faces(k++, f) = index[v.idx()];
    ++f;
  }
  return out;
}

// The part of the convex `piece` where u . x <= offset, as a closed convex
// mesh; empty when too little (or nothing) of it is left.
TriangleMesh Clipped(const TriangleMesh& piece, const Eigen::Vector3d& u, double offset) {
  std::vector<Eigen::Vector3d> kept;
  for (Eigen::Index v = 0; v < piece.num_vertices(); ++v) {
    if (u.dot(piece.vertices.col(v)) <= offset) kept.push_back(piece.vertices.col(v));
  }
  for (Eigen::Index f = 0; f < piece.num_faces(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d a = piece.corner(f, k), b = piece.corner(f, (k + 1) % 3);
      const double da = u.dot(a) - offset, db = u.dot(b) - offset;
      if ((da < 0) != (db < 0)) kept.push_back(a + (da / (da - db)) * (b - a));
    }
  }
  Eigen::Matrix3Xd pts(3, static_cast<Eigen::Index>(kept.size()));
  for (size_t i = 0; i < kept.size(); ++i) pts.col(static_cast<Eigen::Index>(i)) = kept[i];
  return Hull(pts);
}

// About `n` surface samples spread evenly: 4n random samples thinned by
// dart throwing so that no two kept ones are closer than 0.7 x `spacing`
// (random samples alone leave gaps of several spacings, which the pieces
// would not cover).
Surflets EvenSamples(const TriangleMesh& mesh, Eigen::Index n, double spacing) {
  std::mt19937 rng(0x5eed);
  const Surflets dense = SampleSurface(mesh, 4 * n, rng);
  const double r = 0.7 * spacing;
  const double cell = r;
  // Cells packed into one 64-bit key (21 bits a coordinate: +-1e6 cells).
  auto key = [](std::int64_t x, std::int64_t y, std::int64_t z) {
    constexpr std::int64_t kMask = (std::int64_t{1} << 21) - 1;
    return ((x & kMask) << 42) | ((y & kMask) << 21) | (z & kMask);
  };
  std::unordered_map<std::int64_t, std::vector<int>> grid;
  grid.reserve(static_cast<size_t>(n));
  std::vector<int> kept;
  for (Eigen::Index i = 0; i < dense.size(); ++i) {
    const Eigen::Vector3d p = dense.points.col(i);
    const Eigen::Vector3i c = (p / cell).array().floor().cast<int>();
    bool free = true;
    for (int dx = -1; dx <= 1 && free; ++dx)
      for (int dy = -1; dy <= 1 && free; ++dy)
        for (int dz = -1; dz <= 1 && free; ++dz) {
          const auto it = grid.find(key(c.x() + dx, c.y() + dy, c.z() + dz));
          if (it == grid.end()) continue;
          for (int j : it->second) {
            if ((dense.points.col(j) - p).squaredNorm() < r * r) {
              free = false;
              break;
            }
          }
        }
    if (!free) continue;
    grid[key(c.x(), c.y(), c.z())].push_back(static_cast<int>(i));
    kept.push_back(static_cast<int>(i));
  }
  Surflets out;
  out.resize(static_cast<Eigen::Index>(kept.size()));
  for (size_t k = 0; k < kept.size(); ++k) {
    out.points.col(k) = dense.points.col(kept[k]);
    out.normals.col(k) = dense.normals.col(kept[k]);
  }
  return out;
}

// Points checked of a piece while splitting and merging: at least this many
// random ones on its faces, more on a large piece (one per spacing^2 of its
// area), and this many in its volume.
struct CheckDensity {
  int points;
  double spacing;  // metres
};
constexpr CheckDensity kQuick{128, 0.003};
// The final check of every piece: its faces on grids (face_grid.h) of these
// spacings, metres, which bound the largest distance outside over the faces,
// and kFinalVolumePoints random points in its volume.
constexpr double kFinalCoarse = 0.0008;
constexpr double kFinalFine = 0.00025;
constexpr int kFinalVolumePoints = 768;
// Clipping a piece that fails the final check: the plane stands this
// fraction of the split tolerance beyond the surface, at most this many
// times a piece, and none of the group's samples may lie more than
// kClipCoverage (metres) beyond it.
constexpr double kClipBeyond = 0.6;
constexpr int kMaxClips = 6;
constexpr double kClipCoverage = 0.0008;

// A group of samples and, once evaluated, its piece.
struct Group {
  std::vector<int> samples;                                // indices into the samples
  TriangleMesh piece;                                      // empty until evaluated
  double reach = std::numeric_limits<double>::infinity();  // metres outside the object
  bool splittable = true;
  bool checked = false;  // re-measured by the final check
};

class Decomposer {
 public:
  Decomposer(const TriangleMesh& mesh, const ShellPiecesOptions& options, int threads)
      : options_(options), surface_(mesh), closed_(BoundsSolid(mesh)), threads_(threads) {
    const double area = SurfaceArea(mesh);
    const double wanted = area / (options.sample_spacing * options.sample_spacing);
    const double n_wanted = std::clamp(wanted, 1000.0, static_cast<double>(options.max_samples));
    const double spacing = std::sqrt(area / n_wanted);
    samples_ = EvenSamples(mesh, static_cast<Eigen::Index>(n_wanted), spacing);
    const Eigen::Index n = samples_.size();
    const double diagonal = BoundingDiagonal(mesh);
    const double max_depth = options.max_depth_rel * diagonal;
    const double t_near = 1e-6 * diagonal;
    depth_ = Eigen::VectorXd::Zero(n);  // 0: a slab of +-sheet_half_thickness
    if (!closed_) return;
    // Only a ray that leaves the solid through the wall's far side: one
    // that slips through a crack or grazes an edge and meets an outer face
    // would bridge a cavity.
    constexpr int kChunk = 512;
    ParallelFor(static_cast<int>((n + kChunk - 1) / kChunk), threads_, [&](int chunk) {
      const Eigen::Index end = std::min<Eigen::Index>(n, (chunk + 1) * Eigen::Index{kChunk});
      for (Eigen::Index i = chunk * Eigen::Index{kChunk}; i < end; ++i) {
        const SurfaceQueries::Crossing c =
            surface_.FirstCrossing(samples_.points.col(i), -samples_.normals.col(i), t_near);
        if (c.exiting) depth_(i) = std::min(c.t, max_depth);
      }
    });
  }

  bool closed() const { return closed_; }
  int threads() const { return threads_; }
  // Re-measures the group's piece with `n` other points on its faces and `n`
  // in its volume. Safe to call concurrently on different groups.
  // The final check of the group's piece: its reach bounded (faces on
  // grids); where it is too large, the piece is clipped by the plane a
  // little beyond the object's surface across the worst point, as long as
  // none of the group's samples falls farther than kClipCoverage behind the
  // plane, up to kMaxClips times. Safe to call concurrently on different
  // groups.
  void FinalCheck(Group& g) const {
    const double tol = options_.split_tolerance;
    for (int clip = 0;; ++clip) {
      const Reached r = BoundedReach(g.piece, SeedOf(g, 1 + clip));
      g.reach = r.reach;
      if (r.reach <= tol || clip == kMaxClips) return;
      const Eigen::Vector3d q = surface_.ClosestPoint(r.worst);
      const Eigen::Vector3d u = (r.worst - q).normalized();
      const double offset = u.dot(q) + kClipBeyond * tol;
      for (int i : g.samples) {
        const Eigen::Vector3d p = samples_.points.col(i);
        if (u.dot(p) - offset > kClipCoverage) return;
      }
      TriangleMesh clipped = Clipped(g.piece, u, offset);
      if (clipped.empty()) return;
      g.piece = std::move(clipped);
    }
  }
  Eigen::AlignedBox3d Box(const Group& g) const {
    Eigen::AlignedBox3d box;
    for (int i : g.samples) box.extend(samples_.points.col(i));
    return box;
  }
  Eigen::Index num_samples() const { return samples_.size(); }
  int evaluations() const { return evaluations_; }

  // Builds the group's piece and its reach outside the object. Safe to call
  // concurrently on different groups; the result depends on the group only.
  void Evaluate(Group& g) const {
    if (static_cast<int>(g.samples.size()) > options_.unsplit_above) return;
    // Segments no deeper than the group is wide: where walls meet at an
    // edge (a base and a side), deep segments of the two sides would span the
    // corner beyond the solid; a small group stays near its patch.
    const Eigen::AlignedBox3d box = Box(g);
    const double cap = options_.depth_per_width * box.diagonal().norm();
    Eigen::Matrix3Xd pts(3, 2 * g.samples.size());
    for (size_t k = 0; k < g.samples.size(); ++k) {
      const int i = g.samples[k];
      const Eigen::Vector3d p = samples_.points.col(i);
      const Eigen::Vector3d n = samples_.normals.col(i);
      if (depth_(i) > 0) {
        pts.col(2 * k) = p;
        pts.col(2 * k + 1) = p - std::min(depth_(i), cap) * n;
      } else {
        pts.col(2 * k) = p + options_.sheet_half_thickness * n;
        pts.col(2 * k + 1) = p - options_.sheet_half_thickness * n;
      }
    }
    ++evaluations_;
    g.piece = Hull(pts);
    if (g.piece.empty()) {
      // Too few, collinear or coplanar points (a group of one or two
      // samples): a box of +-sheet_half_thickness about each point.
      const double h = options_.sheet_half_thickness;
      Eigen::Matrix3Xd boxed(3, 8 * pts.cols());
      for (int c = 0; c < 8; ++c) {
        const Eigen::Vector3d corner(c & 1 ? h : -h, c & 2 ? h : -h, c & 4 ? h : -h);
        boxed.middleCols(c * pts.cols(), pts.cols()) = pts.colwise() + corner;
      }
      g.piece = Hull(boxed);
    }
    g.reach = Reach(g.piece, kQuick, SeedOf(g, 0));
  }

  // Splits across one of the two principal axes of the samples' positions,
  // at their mean: the one whose halves' pieces reach least outside the
  // object (both halves are evaluated).
  std::pair<Group, Group> Split(const Group& g) {
    const auto n = static_cast<Eigen::Index>(g.samples.size());
    Eigen::Matrix3Xd pts(3, n), nrm(3, n);
    for (Eigen::Index k = 0; k < n; ++k) {
      pts.col(k) = samples_.points.col(g.samples[k]);
      nrm.col(k) = samples_.normals.col(g.samples[k]);
    }
    // Candidate cuts: across the two widest principal axes of the positions,
    // and across the widest one of the normals (the two sides of a crease,
    // a foot ring or a rim, which a cut by position would straddle).
    const Eigen::Matrix3d axes = PrincipalAxes(pts);
    const std::array<std::pair<const Eigen::Matrix3Xd*, Eigen::Vector3d>, 3> cuts = {
        std::make_pair(&pts, Eigen::Vector3d(axes.col(2))),
        std::make_pair(&pts, Eigen::Vector3d(axes.col(1))),
        std::make_pair(&nrm, Eigen::Vector3d(PrincipalAxes(nrm).col(2)))};
    // Too large for a hull: only the widest cut.
    const size_t tried = static_cast<int>(n) > 2 * options_.unsplit_above ? 1 : cuts.size();
    std::vector<std::pair<Group, Group>> halves;
    for (size_t c = 0; c < tried; ++c) {
      const auto& [values, axis] = cuts[c];
      const Eigen::Vector3d mean = values->rowwise().mean();
      std::pair<Group, Group> out;
      for (Eigen::Index k = 0; k < n; ++k) {
        ((values->col(k) - mean).dot(axis) < 0 ? out.first : out.second)
            .samples.push_back(g.samples[k]);
      }
      if (out.first.samples.empty() || out.second.samples.empty()) continue;
      halves.push_back(std::move(out));
    }
    ParallelFor(2 * static_cast<int>(halves.size()), threads_,
                [&](int h) { Evaluate(h % 2 ? halves[h / 2].second : halves[h / 2].first); });
    std::pair<Group, Group> best;
    double best_reach = std::numeric_limits<double>::infinity();
    for (std::pair<Group, Group>& out : halves) {
      const double reach = std::max(out.first.reach, out.second.reach);
      if (best.first.samples.empty() || reach < best_reach) {
        best = std::move(out);
        best_reach = reach;
      }
    }
    return best;
  }

 private:
  // Columns: eigenvectors of the points' covariance, ascending eigenvalues.
  static Eigen::Matrix3d PrincipalAxes(const Eigen::Matrix3Xd& pts) {
    const Eigen::Matrix3Xd c = pts.colwise() - pts.rowwise().mean();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(c * c.transpose());
    return eig.eigenvectors();
  }

  // A seed for the points checking the group's piece: the options' seed,
  // the group's samples and which check (`pass`), so that a group gets the
  // same points whichever thread evaluates it and in whatever order.
  std::uint64_t SeedOf(const Group& g, std::uint64_t pass) const {
    std::uint64_t h = 0x9e3779b97f4a7c15ull * (options_.seed + 1) + pass;
    for (int i : g.samples) h = (h ^ static_cast<std::uint64_t>(i)) * 0x100000001b3ull;
    return h;
  }

  double Outside(const Eigen::Vector3d& p) const {
    return closed_ ? surface_.OutsideDistance(p) : surface_.Distance(p);
  }
  // Outside, signed: minus the depth inside a closed object.
  double Signed(const Eigen::Vector3d& p) const {
    return closed_ ? surface_.SignedDistance(p) : surface_.Distance(p);
  }

  // The largest distance outside the object of the grid points on the
  // piece's faces (within kFinalFine / sqrt(2) of the faces' largest where
  // it comes near the tolerance) and of random points in its volume, and the
  // point found farthest outside.
  struct Reached {
    double reach = 0.0;
    Eigen::Vector3d worst = Eigen::Vector3d::Zero();
  };
  Reached BoundedReach(const TriangleMesh& piece, std::uint64_t seed) const {
    const double tol = options_.split_tolerance;
    const FaceMax faces = LipschitzFaceMax(
        piece, [&](const Eigen::Vector3d& p) { return Signed(p); }, kFinalCoarse, kFinalFine, tol,
        2 * tol);
    Reached out{faces.found, faces.argmax};
    std::mt19937 rng(static_cast<std::uint32_t>(seed ^ (seed >> 32)));
    const Surflets on = SampleSurface(piece, kFinalVolumePoints, rng);
    const Eigen::Vector3d centroid = piece.vertices.rowwise().mean();
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (Eigen::Index i = 0; i < on.size() && out.reach <= 2 * tol; ++i) {
      const Eigen::Vector3d p = centroid + std::cbrt(unit(rng)) * (on.points.col(i) - centroid);
      const double d = Outside(p);
      if (d > out.reach) {
        out.reach = d;
        out.worst = p;
      }
    }
    return out;
  }

  // Largest distance outside the object of the piece's vertices and of
  // points on its faces and in its volume (drawn with `seed`).
  double Reach(const TriangleMesh& piece, const CheckDensity& density, std::uint64_t seed) const {
    std::mt19937 rng(static_cast<std::uint32_t>(seed ^ (seed >> 32)));
    const double by_area = SurfaceArea(piece) / (density.spacing * density.spacing);
    const Surflets on = SampleSurface(
        piece, std::max<Eigen::Index>(density.points, static_cast<Eigen::Index>(by_area)), rng);
    const Eigen::Vector3d centroid = piece.vertices.rowwise().mean();
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    double worst = 0.0;
    auto test = [&](const Eigen::Vector3d& p) { worst = std::max(worst, Outside(p)); };
    // A piece far beyond the tolerance needs no exact figure: stop early.
    const double enough = 2 * options_.split_tolerance;
    for (Eigen::Index v = 0; v < piece.num_vertices() && worst <= enough; ++v)
      test(piece.vertices.col(v));
    for (Eigen::Index i = 0; i < on.size() && worst <= enough; ++i) {
      test(on.points.col(i));
      if (i < density.points) test(centroid + std::cbrt(unit(rng)) * (on.points.col(i) - centroid));
    }
    return worst;
  }

  const ShellPiecesOptions& options_;
  SurfaceQueries surface_;
  bool closed_;
  int threads_;
  Surflets samples_;
  Eigen::VectorXd depth_;  // (N) metres of material inward of each sample; 0: a slab
  mutable std::atomic<int> evaluations_{0};
};

}  // namespace

// Splitting may go this many times past max_pieces before the merge pass.
constexpr int kOversplit = 3;

// Splits the group reaching farthest outside the object until every group
// is within the tolerance or there are kOversplit x max_pieces groups.
void SplitWorst(Decomposer& dec, const ShellPiecesOptions& options, std::vector<Group>& groups) {
  while (true) {
    int worst = -1;
    for (size_t k = 0; k < groups.size(); ++k) {
      const Group& g = groups[k];
      if (!g.splittable || g.reach <= options.split_tolerance) continue;
      if (worst < 0 || g.reach > groups[worst].reach) worst = static_cast<int>(k);
    }
    if (worst < 0 || static_cast<int>(groups.size()) >= kOversplit * options.max_pieces) break;
    auto [a, b] = dec.Split(groups[worst]);
    if (a.samples.empty() || b.samples.empty()) {
      groups[worst].splittable = false;
      continue;
    }
    groups[worst] = std::move(a);
    groups.push_back(std::move(b));
  }
}

// Merges pairs of neighbouring groups (their samples' boxes within two
// sample spacings) whose joint piece stays within the tolerance, smallest
// joint box first, until no pair merges: splitting worst-first leaves
// halves that a neighbour from another branch could have taken.
void MergeNeighbours(Decomposer& dec, const ShellPiecesOptions& options,
                     std::vector<Group>& groups) {
  const double gap = 2 * options.sample_spacing;
  std::vector<Eigen::AlignedBox3d> boxes(groups.size());
  for (size_t k = 0; k < groups.size(); ++k) boxes[k] = dec.Box(groups[k]);
  std::vector<std::vector<char>> tried(groups.size(), std::vector<char>(groups.size(), 0));
  while (true) {
    int best_a = -1, best_b = -1;
    double best_size = std::numeric_limits<double>::infinity();
    for (size_t a = 0; a < groups.size(); ++a) {
      for (size_t b = a + 1; b < groups.size(); ++b) {
        if (tried[a][b]) continue;
        Eigen::AlignedBox3d ea = boxes[a];
        ea.min().array() -= gap;
        ea.max().array() += gap;
        if (!ea.intersects(boxes[b])) continue;
        const double size = boxes[a].merged(boxes[b]).diagonal().norm();
        if (size < best_size) {
          best_size = size;
          best_a = static_cast<int>(a);
          best_b = static_cast<int>(b);
        }
      }
    }
    if (best_a < 0) return;
    tried[best_a][best_b] = 1;
    Group joint;
    joint.samples = groups[best_a].samples;
    joint.samples.insert(joint.samples.end(), groups[best_b].samples.begin(),
                         groups[best_b].samples.end());
    dec.Evaluate(joint);
    if (joint.reach > options.split_tolerance) continue;
    groups[best_a] = std::move(joint);
    boxes[best_a] = boxes[best_a].merged(boxes[best_b]);
    groups.erase(groups.begin() + best_b);
    boxes.erase(boxes.begin() + best_b);
    tried.erase(tried.begin() + best_b);
    for (auto& row : tried) row.erase(row.begin() + best_b);
    for (size_t k = 0; k < groups.size(); ++k)
      tried[std::min<size_t>(k, best_a)][std::max<size_t>(k, best_a)] = 0;
  }
}

// Merges neighbouring groups (boxes within two sample spacings), the pair
// whose joint piece reaches least outside the object first, until at most
// max_pieces are left: for an object whose detail the pieces cannot follow
// at the tolerance, the pieces that reach least beyond it.
void MergeToBudget(Decomposer& dec, const ShellPiecesOptions& options, std::vector<Group>& groups) {
  const double gap = 2 * options.sample_spacing;
  std::vector<Eigen::AlignedBox3d> boxes(groups.size());
  for (size_t k = 0; k < groups.size(); ++k) boxes[k] = dec.Box(groups[k]);
  std::vector<char> alive(groups.size(), 1);
  struct Candidate {
    int a, b;
    Group joint;  // quick check first, then the final one before it is taken
  };
  std::vector<Candidate> candidates;
  // Candidates of `a` with its neighbours (only those after it: `later`).
  auto add_pairs = [&](int a, bool later) {
    const size_t first = candidates.size();
    Eigen::AlignedBox3d grown = boxes[a];
    grown.min().array() -= gap;
    grown.max().array() += gap;
    for (size_t b = 0; b < groups.size(); ++b) {
      if (static_cast<int>(b) == a || !alive[b] || (later && static_cast<int>(b) < a)) continue;
      if (!grown.intersects(boxes[b])) continue;
      Candidate c{std::min(a, static_cast<int>(b)), std::max(a, static_cast<int>(b)), {}};
      c.joint.samples = groups[c.a].samples;
      c.joint.samples.insert(c.joint.samples.end(), groups[c.b].samples.begin(),
                             groups[c.b].samples.end());
      candidates.push_back(std::move(c));
    }
    ParallelFor(static_cast<int>(candidates.size() - first), dec.threads(),
                [&](int i) { dec.Evaluate(candidates[first + i].joint); });
  };
  for (size_t a = 0; a < groups.size(); ++a) add_pairs(static_cast<int>(a), true);
  int count = static_cast<int>(groups.size());
  while (count > options.max_pieces && !candidates.empty()) {
    const auto best = std::min_element(
        candidates.begin(), candidates.end(),
        [](const Candidate& x, const Candidate& y) { return x.joint.reach < y.joint.reach; });
    if (!best->joint.checked) {
      // Lazily: the quick check underestimates; the pair is taken only when
      // it still reaches least after the final check.
      dec.FinalCheck(best->joint);
      best->joint.checked = true;
      continue;
    }
    const int a = best->a, b = best->b;
    groups[a] = std::move(best->joint);
    boxes[a] = boxes[a].merged(boxes[b]);
    alive[b] = 0;
    --count;
    candidates.erase(std::remove_if(candidates.begin(), candidates.end(),
                                    [&](const Candidate& c) {
                                      return c.a == a || c.b == a || c.a == b || c.b == b;
                                    }),
                     candidates.end());
    add_pairs(a, false);
  }
  std::vector<Group> kept;
  for (size_t k = 0; k < groups.size(); ++k) {
    if (alive[k]) kept.push_back(std::move(groups[k]));
  }
  groups = std::move(kept);
}

bool ShellPiecesOptions::IsValid(std::string* error) const {
  auto fail = [&](const char* why) {
    if (error) *error = why;
    return false;
  };
  if (max_pieces < 1) return fail("max_pieces must be >= 1");
  if (!(split_tolerance > 0)) return fail("split_tolerance must be > 0");
  if (!(sample_spacing > 0)) return fail("sample_spacing must be > 0");
  if (max_samples < 1000) return fail("max_samples must be >= 1000");
  if (!(sheet_half_thickness > 0)) return fail("sheet_half_thickness must be > 0");
  if (!(max_depth_rel > 0)) return fail("max_depth_rel must be > 0");
  if (!(depth_per_width > 0)) return fail("depth_per_width must be > 0");
  if (unsplit_above < 8) return fail("unsplit_above must be >= 8");
  if (threads < 0) return fail("threads must be >= 0");
  return true;
}

ShellPiecesResult ShellConvexPieces(const TriangleMesh& mesh, const std::string& name,
                                    const ShellPiecesOptions& options) {
  std::string why;
  KG_CHECK_ARG(options.IsValid(&why), "options: ", why);
  KG_CHECK_ARG(!mesh.empty(), "mesh: no faces");
  const int threads = options.threads > 0 ? options.threads : DefaultBuildThreads();
  Decomposer dec(mesh, options, threads);
  std::vector<Group> groups(1);
  groups[0].samples.resize(dec.num_samples());
  for (Eigen::Index i = 0; i < dec.num_samples(); ++i) groups[0].samples[i] = static_cast<int>(i);
  dec.Evaluate(groups[0]);
  SplitWorst(dec, options, groups);
  const int split_groups = static_cast<int>(groups.size());
  MergeNeighbours(dec, options, groups);
  const int merged_groups = static_cast<int>(groups.size());
  // The quick checks miss thin slivers now and then: check every piece with
  // more points and split again where needed (no merging after that), until
  // every piece has passed the finer check.
  constexpr int kFinalRounds = 10;
  for (int round = 0;; ++round) {
    ParallelFor(static_cast<int>(groups.size()), threads, [&](int k) {
      if (groups[k].checked) return;
      dec.FinalCheck(groups[k]);
      groups[k].checked = true;
    });
    const bool all_within = std::all_of(groups.begin(), groups.end(), [&](const Group& g) {
      return g.reach <= options.split_tolerance;
    });
    if (all_within || round == kFinalRounds) break;
    if (options.fit_to_max_pieces && static_cast<int>(groups.size()) >= options.max_pieces) break;
    SplitWorst(dec, options, groups);
  }
  if (options.fit_to_max_pieces && static_cast<int>(groups.size()) > options.max_pieces) {
    MergeToBudget(dec, options, groups);
  }
  ShellPiecesResult out;
  out.closed = dec.closed();
  out.samples = static_cast<int>(dec.num_samples());
  const Group* worst = &groups[0];
  for (const Group& g : groups) {
    if (g.reach > worst->reach) worst = &g;
  }
  out.worst_reach = worst->reach;
  out.hull_evaluations = dec.evaluations();
  out.split_groups = split_groups;
  out.final_splits = static_cast<int>(groups.size()) - merged_groups;
  out.within_tolerance = out.worst_reach <= options.split_tolerance;
  if (!options.fit_to_max_pieces &&
      (!out.within_tolerance || static_cast<int>(groups.size()) > options.max_pieces)) {
    std::ostringstream msg;
    msg.precision(3);
    msg << name << ": the collision decomposition needs more than " << options.max_pieces
        << " convex pieces to keep every piece within " << 1000 * options.split_tolerance
        << " mm of the surface (worst " << 1000 * out.worst_reach << " mm";
    if (!worst->piece.empty()) {
      const Eigen::Vector3d c = BoundingBox(worst->piece).center();
      msg << ", a piece about (" << c.x() << ", " << c.y() << ", " << c.z() << ") m";
    }
    msg << "); the mesh has detail finer than the pieces can follow";
    throw InputError(msg.str());
  }
  for (Group& g : groups) out.pieces.push_back(std::move(g.piece));
  return out;
}

}  // namespace kg
