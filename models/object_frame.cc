#include "models/object_frame.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <sstream>
#include <unordered_map>
#include <vector>

#include "runtime/common/error.h"

namespace kg {
namespace {

// A line: a point on it and a unit direction.
struct Axis {
  Eigen::Vector3d c;
  Eigen::Vector3d a;
};

struct AxisFit {
  Axis axis;
  double residual = 0;  // RMS over inliers, metres
  double inliers = 0;   // fraction
};

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

// Robust fit of the axis of revolution from `start`: every normal line meets
// the axis, det[p - c, a, n] = (p - c) . (a x n) = 0. Alternates the point
// (linear least squares across a) and the direction (smallest eigenvector)
// under Tukey weights.
AxisFit FitAxis(const Surflets& s, const Axis& start, double diagonal) {
  Axis ax = start;
  const Eigen::Index n = s.size();
  Eigen::VectorXd w = Eigen::VectorXd::Ones(n);
  Eigen::VectorXd r(n);
  auto residuals = [&] {
    for (Eigen::Index i = 0; i < n; ++i)
      r(i) = (s.points.col(i) - ax.c).dot(ax.a.cross(s.normals.col(i)));
  };
  for (int iter = 0; iter < 12; ++iter) {
    residuals();
    std::vector<double> abs_r(static_cast<size_t>(n));
    for (Eigen::Index i = 0; i < n; ++i) abs_r[static_cast<size_t>(i)] = std::abs(r(i));
    const double scale = std::max(1.4826 * Median(abs_r), 1e-4 * diagonal);
    const double cut = 4.685 * scale;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double u = r(i) / cut;
      w(i) = std::abs(u) < 1.0 ? (1 - u * u) * (1 - u * u) : 0.0;
    }
    // Point: minimise sum w ((p - c) . m)^2, m = a x n; c's component along a is kept.
    Eigen::Matrix3d A = 1e-9 * Eigen::Matrix3d::Identity() + ax.a * ax.a.transpose();
    Eigen::Vector3d b = ax.a * ax.a.dot(ax.c);
    for (Eigen::Index i = 0; i < n; ++i) {
      const Eigen::Vector3d m = ax.a.cross(s.normals.col(i));
      A += w(i) * m * m.transpose();
      b += w(i) * m * m.dot(s.points.col(i));
    }
    ax.c = A.ldlt().solve(b);
    // Direction: minimise sum w (a . (n x (p - c)))^2 with |a| = 1.
    Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
    for (Eigen::Index i = 0; i < n; ++i) {
      const Eigen::Vector3d m = s.normals.col(i).cross(s.points.col(i) - ax.c);
      M += w(i) * m * m.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(M);
    Eigen::Vector3d a = eig.eigenvectors().col(0);
    if (a.dot(ax.a) < 0) a = -a;
    ax.a = a.normalized();
  }
  residuals();
  AxisFit fit;
  fit.axis = ax;
  double sum = 0, count = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (w(i) > 0) {
      sum += r(i) * r(i);
      ++count;
    }
  }
  fit.residual = count > 0 ? std::sqrt(sum / count) : 0.0;
  fit.inliers = count / static_cast<double>(n);
  return fit;
}

// Points in a hash grid of `cell` metres: the distance from q to the nearest
// one, when it lies within `cell`.
class PointGrid {
 public:
  PointGrid(const Eigen::Matrix3Xd& points, double cell) : points_(points), cell_(cell) {
    for (Eigen::Index i = 0; i < points.cols(); ++i) cells_[Key(Cell(points.col(i)))].push_back(i);
  }
  // Infinity when no point lies within the cell size.
  double NearestWithinCell(const Eigen::Vector3d& q) const {
    const Eigen::Array3i c = Cell(q);
    double best = cell_ * cell_;
    bool any = false;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = cells_.find(Key(c + Eigen::Array3i(dx, dy, dz)));
          if (it == cells_.end()) continue;
          for (Eigen::Index i : it->second) {
            const double d2 = (points_.col(i) - q).squaredNorm();
            if (d2 <= best) {
              best = d2;
              any = true;
            }
          }
        }
    return any ? std::sqrt(best) : std::numeric_limits<double>::infinity();
  }

 private:
  Eigen::Array3i Cell(const Eigen::Vector3d& p) const {
    return (p.array() / cell_).floor().cast<int>();
  }
  static std::int64_t Key(const Eigen::Array3i& c) {
    return (static_cast<std::int64_t>(c.x()) * 73856093) ^
           (static_cast<std::int64_t>(c.y()) * 19349663) ^
           (static_cast<std::int64_t>(c.z()) * 83492791);
  }
  const Eigen::Matrix3Xd& points_;
  double cell_;
  std::unordered_map<std::int64_t, std::vector<Eigen::Index>> cells_;
};

// Fractions of `queries` turned about `axis` by 7 angles that land farther
// than `tolerance` and than the grid's cell (the wide tolerance) from the
// surface.
struct TurnedMisses {
  double beyond_tolerance = 0;
  double beyond_wide = 0;
};

TurnedMisses SymmetryOutliers(const Eigen::Matrix3Xd& queries, const PointGrid& grid,
                              const Axis& axis, double tolerance) {
  std::int64_t off = 0, far = 0, total = 0;
  for (int k = 1; k <= 7; ++k) {
    const Eigen::Matrix3d R = AxisAngle(axis.a, 2.0 * M_PI * k / 8.0 + 0.1);
    for (Eigen::Index i = 0; i < queries.cols(); ++i) {
      const Eigen::Vector3d q = axis.c + R * (queries.col(i) - axis.c);
      const double d = grid.NearestWithinCell(q);
      off += d > tolerance ? 1 : 0;
      far += std::isinf(d) ? 1 : 0;
      ++total;
    }
  }
  return {static_cast<double>(off) / static_cast<double>(total),
          static_cast<double>(far) / static_cast<double>(total)};
}

// Heights along `axis` of the lowest and highest vertex, and how deep the
// surface near the axis lies below the top and above the bottom.
struct Ends {
  double h_min = 0, h_max = 0;
  double depth_top = 0, depth_bottom = 0;
  double radius = 0;  // largest distance of a vertex from the axis
};

Ends MeasureEnds(const TriangleMesh& mesh, const Surflets& dense, const Axis& axis) {
  Ends e;
  e.h_min = std::numeric_limits<double>::infinity();
  e.h_max = -e.h_min;
  for (Eigen::Index v = 0; v < mesh.num_vertices(); ++v) {
    const Eigen::Vector3d d = mesh.vertices.col(v) - axis.c;
    const double h = d.dot(axis.a);
    e.h_min = std::min(e.h_min, h);
    e.h_max = std::max(e.h_max, h);
    e.radius = std::max(e.radius, (d - h * axis.a).norm());
  }
  double near_min = e.h_max, near_max = e.h_min;
  bool any = false;
  for (Eigen::Index i = 0; i < dense.size(); ++i) {
    const Eigen::Vector3d d = dense.points.col(i) - axis.c;
    const double h = d.dot(axis.a);
    if ((d - h * axis.a).norm() > 0.15 * e.radius) continue;
    near_min = std::min(near_min, h);
    near_max = std::max(near_max, h);
    any = true;
  }
  if (any) {
    e.depth_top = e.h_max - near_max;
    e.depth_bottom = near_min - e.h_min;
  }
  return e;
}

}  // namespace

bool ObjectFrameOptions::IsValid(std::string* error) const {
  auto fail = [&](const char* why) {
    if (error) *error = why;
    return false;
  };
  if (up_F && !(up_F->allFinite() && std::abs(up_F->norm() - 1.0) < 1e-6))
    return fail("up_F must be a unit vector");
  if (fit_samples < 100) return fail("fit_samples must be >= 100");
  if (target_samples < fit_samples) return fail("target_samples must be >= fit_samples");
  if (!(symmetry_tolerance_rel > 0.0 && symmetry_tolerance_rel < 0.2))
    return fail("symmetry_tolerance_rel must be in (0, 0.2)");
  if (!(symmetry_tolerance_min >= 0.0)) return fail("symmetry_tolerance_min must be >= 0");
  if (!(symmetry_max_outliers > 0.0 && symmetry_max_outliers < 1.0))
    return fail("symmetry_max_outliers must be in (0, 1)");
  if (!(symmetry_decision_factor >= 1.0 && symmetry_decision_factor <= 10.0))
    return fail("symmetry_decision_factor must be in [1, 10]");
  if (!(ambiguous_depth_rel >= 0.0 && ambiguous_depth_rel < 1.0))
    return fail("ambiguous_depth_rel must be in [0, 1)");
  return true;
}

std::string ObjectFrameResult::BriefReport() const {
  std::ostringstream s;
  s.precision(3);
  s << "axis (" << axis_F.x() << " " << axis_F.y() << " " << axis_F.z() << ") in the file, fit "
    << 1e3 * fit_residual << " mm RMS over " << 100 * fit_inliers << "% of the surface\n"
    << "  symmetry " << ToString(symmetry) << (symmetry_given ? " (given)" : " (detected)") << ": "
    << 100 * symmetry_outliers_wide << "% of the surface turned about the axis misses it by more "
    << "than " << 1e3 * symmetry_tolerance_wide << " mm (" << 100 * symmetry_outliers
    << "% by more than " << 1e3 * symmetry_tolerance << " mm)\n"
    << "  up       "
    << (up_given       ? "given"
        : up_ambiguous ? "ambiguous (both ends closed: the "
                         "file's direction kept)"
                       : "the opening faces up")
    << "; depth at the axis from the top " << 1e3 * depth_top << " mm, from the bottom "
    << 1e3 * depth_bottom << " mm\n"
    << "  centring origin at (" << 1e3 * origin_F.x() << " " << 1e3 * origin_F.y() << " "
    << 1e3 * origin_F.z() << ") mm in the file, axis " << 1e3 * axis_offset
    << " mm from the file origin; height " << 1e3 * height << " mm, diameter " << 1e3 * diameter
    << " mm";
  return s.str();
}

ObjectFrameResult FindObjectFrame(const TriangleMesh& mesh, const ObjectFrameOptions& options) {
  std::string why;
  KG_CHECK_ARG(options.IsValid(&why), "invalid options: ", why);
  KG_CHECK_ARG(!mesh.empty(), "the mesh has no faces");
  const auto t0 = std::chrono::steady_clock::now();
  const double diagonal = BoundingDiagonal(mesh);
  std::mt19937 rng(options.seed);
  const Surflets fit = SampleSurface(mesh, options.fit_samples, rng);
  const Surflets dense = SampleSurface(mesh, options.target_samples, rng);

  // Candidates: principal axes of the surface (or the given up direction).
  const Eigen::Vector3d centroid = dense.points.rowwise().mean();
  const Eigen::Matrix3Xd centred = dense.points.colwise() - centroid;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> pca(centred * centred.transpose());
  std::vector<Eigen::Vector3d> candidates;
  if (options.up_F) {
    candidates.push_back(*options.up_F);
  } else {
    for (int k = 0; k < 3; ++k) candidates.push_back(pca.eigenvectors().col(k));
  }

  // Symmetry tolerance: relative to the size, never below the dense samples' spacing.
  const double spacing = std::sqrt(SurfaceArea(mesh) / static_cast<double>(dense.size()));
  const double tol = std::max(
      {options.symmetry_tolerance_rel * diagonal, options.symmetry_tolerance_min, 1.5 * spacing});
  const double wide = options.symmetry_decision_factor * tol;
  const PointGrid grid(dense.points, wide);

  ObjectFrameResult out;
  out.symmetry_tolerance = tol;
  double best = std::numeric_limits<double>::infinity();
  TurnedMisses best_misses;
  AxisFit chosen;
  for (const Eigen::Vector3d& a0 : candidates) {
    AxisFit f = FitAxis(fit, Axis{centroid, a0}, diagonal);
    if (options.up_F && f.axis.a.dot(*options.up_F) < std::cos(20.0 * M_PI / 180.0)) {
      // The object has no axis near the given up direction: use it as it is.
      f.axis = Axis{centroid, *options.up_F};
    }
    const TurnedMisses misses = SymmetryOutliers(fit.points, grid, f.axis, tol);
    if (misses.beyond_tolerance < best) {
      best = misses.beyond_tolerance;
      best_misses = misses;
      chosen = f;
    }
  }
  out.fit_residual = chosen.residual;
  out.fit_inliers = chosen.inliers;
  out.symmetry_outliers = best_misses.beyond_tolerance;
  out.symmetry_outliers_wide = best_misses.beyond_wide;
  out.symmetry_tolerance_wide = wide;
  out.symmetric = best_misses.beyond_wide < options.symmetry_max_outliers;
  out.symmetry_given = options.symmetry.has_value();
  out.symmetry =
      options.symmetry.value_or(out.symmetric ? Symmetry::kContinuousZ : Symmetry::kNone);

  // Up: given, or the opening.
  Axis axis = chosen.axis;
  Ends ends = MeasureEnds(mesh, dense, axis);
  out.up_given = options.up_F.has_value();
  if (out.up_given) {
    if (axis.a.dot(*options.up_F) < 0) axis.a = -axis.a;
  } else {
    const double height = ends.h_max - ends.h_min;
    if (std::abs(ends.depth_top - ends.depth_bottom) <= options.ambiguous_depth_rel * height) {
      out.up_ambiguous = true;
      Eigen::Index k = 0;
      axis.a.cwiseAbs().maxCoeff(&k);
      if (axis.a(k) < 0) axis.a = -axis.a;
    } else if (ends.depth_bottom > ends.depth_top) {
      axis.a = -axis.a;
    }
  }
  ends = MeasureEnds(mesh, dense, axis);
  out.depth_top = ends.depth_top;
  out.depth_bottom = ends.depth_bottom;
  out.height = ends.h_max - ends.h_min;
  out.diameter = 2.0 * ends.radius;
  out.axis_F = axis.a;
  out.origin_F = axis.c + ends.h_min * axis.a;
  out.axis_offset = (out.origin_F - out.origin_F.dot(axis.a) * axis.a).norm();

  // x: the file axis least aligned with z, made orthogonal to it.
  Eigen::Index k = 0;
  axis.a.cwiseAbs().minCoeff(&k);
  Eigen::Vector3d x = Eigen::Vector3d::Unit(k);
  x = (x - x.dot(axis.a) * axis.a).normalized();
  Eigen::Matrix3d R_OF;
  R_OF.row(0) = x.transpose();
  R_OF.row(1) = axis.a.cross(x).transpose();
  R_OF.row(2) = axis.a.transpose();
  out.X_OF = MakePose(R_OF, -R_OF * out.origin_F);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace kg
