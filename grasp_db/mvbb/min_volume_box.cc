#include "grasp_db/mvbb/min_volume_box.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <vector>

#include "grasp_db/mvbb/convex_hull_2d.h"
#include "runtime/common/error.h"

namespace kg {
namespace {

constexpr int kMaxMoves = 64;      // bound on accepted pattern-search moves per start
constexpr double kMinGain = 1e-4;  // a move must shrink the volume by this fraction

// Directions spread over the unit sphere (Fibonacci lattice); `hemisphere`
// keeps z >= 0 only.
std::vector<Eigen::Vector3d> FibonacciDirections(int n, bool hemisphere) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(n);
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = hemisphere ? 1.0 - (i + 0.5) / n : 1.0 - 2.0 * (i + 0.5) / n;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    out.emplace_back(r * std::cos(golden * i), r * std::sin(golden * i), z);
  }
  return out;
}

// Unit vectors (u, v) completing `a` to a right-handed basis (u, v, a).
void Complete(const Eigen::Vector3d& a, Eigen::Vector3d* u, Eigen::Vector3d* v) {
  const Eigen::Vector3d t =
      std::abs(a.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  *u = (t - t.dot(a) * a).normalized();
  *v = a.cross(*u);
}

struct AxisFit {
  double volume = INFINITY;
  Eigen::Matrix3d R =
      Eigen::Matrix3d::Identity();  // columns: box axes, column 2 = the searched axis
};

// The best box with one axis fixed to `a` (unit) over `pts`.
AxisFit FitAroundAxis(const Eigen::Matrix3Xd& pts, const Eigen::Vector3d& a,
                      std::vector<Eigen::Vector2d>* scratch) {
  Eigen::Vector3d u, v;
  Complete(a, &u, &v);
  scratch->resize(pts.cols());
  double hmin = INFINITY, hmax = -INFINITY;
  for (Eigen::Index i = 0; i < pts.cols(); ++i) {
    const Eigen::Vector3d p = pts.col(i);
    (*scratch)[i] = Eigen::Vector2d(p.dot(u), p.dot(v));
    const double h = p.dot(a);
    hmin = std::min(hmin, h);
    hmax = std::max(hmax, h);
  }
  const Rectangle2d rect = MinAreaRectangle(ConvexHull(*scratch));
  AxisFit fit;
  fit.volume = rect.area() * (hmax - hmin);
  const Eigen::Vector3d e0 = rect.axis_u.x() * u + rect.axis_u.y() * v;
  fit.R.col(0) = e0;
  fit.R.col(1) = a.cross(e0);
  fit.R.col(2) = a;
  return fit;
}

// The points that are extreme along some direction of a spherical lattice.
Eigen::Matrix3Xd ExtremePoints(const Eigen::Matrix3Xd& pts, int num_directions) {
  std::vector<char> keep(pts.cols(), 0);
  const Eigen::Vector3d c = pts.rowwise().mean();
  for (const Eigen::Vector3d& d : FibonacciDirections(num_directions, false)) {
    Eigen::Index best = 0;
    (d.transpose() * (pts.colwise() - c)).maxCoeff(&best);
    keep[best] = 1;
  }
  // The coordinate extremes too, so an axis-aligned box is never missed.
  for (int k = 0; k < 3; ++k) {
    Eigen::Index lo = 0, hi = 0;
    pts.row(k).minCoeff(&lo);
    pts.row(k).maxCoeff(&hi);
    keep[lo] = keep[hi] = 1;
  }
  const Eigen::Index m = std::count(keep.begin(), keep.end(), 1);
  Eigen::Matrix3Xd out(3, m);
  for (Eigen::Index i = 0, j = 0; i < pts.cols(); ++i) {
    if (keep[i]) out.col(j++) = pts.col(i);
  }
  return out;
}

}  // namespace

bool MinVolumeBoxOptions::IsValid(std::string* error) const {
  auto fail = [&](const char* m) {
    if (error) *error = m;
    return false;
  };
  if (directions < 1) return fail("directions must be >= 1");
  if (refine_starts < 1) return fail("refine_starts must be >= 1");
  if (!(min_step > 0.0) || min_step > 0.5) return fail("min_step must be in (0, 0.5] radians");
  if (extreme_directions < 0) return fail("extreme_directions must be >= 0");
  return true;
}

double VolumeAlongAxes(const Eigen::Matrix3Xd& points_F, const Eigen::Matrix3d& R_FB) {
  const Eigen::Matrix3Xd q = R_FB.transpose() * points_F;
  return (q.rowwise().maxCoeff() - q.rowwise().minCoeff()).prod();
}

OrientedBox MinVolumeBox(const Eigen::Matrix3Xd& points_F, const MinVolumeBoxOptions& options) {
  std::string why;
  KG_CHECK_ARG(options.IsValid(&why), "invalid options: ", why);
  KG_CHECK_ARG(points_F.cols() >= 1, "need at least one point");
  KG_CHECK_ARG(points_F.allFinite(), "points must be finite");

  const Eigen::Matrix3Xd search =
      options.extreme_directions > 0 && points_F.cols() > options.extreme_directions
          ? ExtremePoints(points_F, options.extreme_directions)
          : points_F;
  std::vector<Eigen::Vector2d> scratch;

  // Candidate axes: PCA axes and the hemisphere lattice.
  std::vector<Eigen::Vector3d> axes;
  const Eigen::Vector3d mean = search.rowwise().mean();
  const Eigen::Matrix3Xd centred = search.colwise() - mean;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> pca(centred * centred.transpose());
  for (int k = 0; k < 3; ++k) axes.push_back(pca.eigenvectors().col(k).normalized());
  for (const auto& d : FibonacciDirections(options.directions, true)) axes.push_back(d);

  std::vector<std::pair<double, Eigen::Vector3d>> ranked;
  ranked.reserve(axes.size());
  for (const auto& a : axes) ranked.emplace_back(FitAroundAxis(search, a, &scratch).volume, a);
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const auto& x, const auto& y) { return x.first < y.first; });

  // Pattern search on the sphere from the best few candidates.
  AxisFit best;
  const double initial_step = std::sqrt(2.0 * M_PI / options.directions);
  const int starts = std::min<int>(options.refine_starts, static_cast<int>(ranked.size()));
  for (int s = 0; s < starts; ++s) {
    Eigen::Vector3d a = ranked[s].second;
    AxisFit current = FitAroundAxis(search, a, &scratch);
    int moves = 0;
    for (double step = initial_step; step >= options.min_step && moves < kMaxMoves;) {
      Eigen::Vector3d t1, t2;
      Complete(a, &t1, &t2);
      AxisFit best_neighbour;
      Eigen::Vector3d best_axis = a;
      for (int k = 0; k < 8; ++k) {
        const double phi = k * M_PI / 4.0;
        const Eigen::Vector3d b =
            (a + std::tan(step) * (std::cos(phi) * t1 + std::sin(phi) * t2)).normalized();
        const AxisFit f = FitAroundAxis(search, b, &scratch);
        if (f.volume < best_neighbour.volume) {
          best_neighbour = f;
          best_axis = b;
        }
      }
      if (best_neighbour.volume < current.volume * (1.0 - kMinGain)) {
        current = best_neighbour;
        a = best_axis;
        ++moves;
      } else {
        step *= 0.5;
      }
    }
    if (current.volume < best.volume) best = current;
  }

  // Fit the final box to every point along the chosen axes.
  const Eigen::Matrix3Xd q = best.R.transpose() * points_F;
  const Eigen::Vector3d lo = q.rowwise().minCoeff(), hi = q.rowwise().maxCoeff();
  OrientedBox box;
  box.X_FB = MakePose(best.R, best.R * (0.5 * (lo + hi)));
  box.half_extents = 0.5 * (hi - lo);
  return box;
}

}  // namespace kg
