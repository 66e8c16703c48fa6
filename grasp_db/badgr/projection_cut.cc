#include "grasp_db/badgr/projection_cut.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "grasp_db/mvbb/convex_hull_2d.h"
#include "runtime/common/error.h"

namespace kg {
namespace {

bool LexLess(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
}

// Occupancy raster of the projected points over [-hx, hx] x [-hy, hy].
class Raster {
 public:
  Raster(const std::vector<Eigen::Vector2d>& pts, double hx, double hy, double cell)
      : hx_(hx), hy_(hy), cell_(cell) {
    nx_ = std::max(1, static_cast<int>(std::ceil(2.0 * hx / cell)));
    ny_ = std::max(1, static_cast<int>(std::ceil(2.0 * hy / cell)));
    occ_.assign(static_cast<size_t>(nx_) * ny_, 0);
    for (const auto& p : pts) occ_[Index(Cx(p.x()), Cy(p.y()))] = 1;
  }
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  double cell() const { return cell_; }
  int Cx(double x) const {
    return std::clamp(static_cast<int>(std::floor((x + hx_) / cell_)), 0, nx_ - 1);
  }
  int Cy(double y) const {
    return std::clamp(static_cast<int>(std::floor((y + hy_) / cell_)), 0, ny_ - 1);
  }
  bool Occupied(int ix, int iy) const {
    return ix >= 0 && iy >= 0 && ix < nx_ && iy < ny_ && occ_[Index(ix, iy)] != 0;
  }
  bool OccupiedNear(const Eigen::Vector2d& p) const {
    const int cx = Cx(p.x()), cy = Cy(p.y());
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        if (Occupied(cx + dx, cy + dy)) return true;
      }
    }
    return false;
  }
  Eigen::Vector2d Centre(int ix, int iy) const {
    return Eigen::Vector2d(-hx_ + (ix + 0.5) * cell_, -hy_ + (iy + 0.5) * cell_);
  }
  // Occupied cells with an empty 4-neighbour or on the border, sorted by (x, y).
  std::vector<Eigen::Vector2d> BoundaryCells() const {
    std::vector<Eigen::Vector2d> out;
    for (int ix = 0; ix < nx_; ++ix) {
      for (int iy = 0; iy < ny_; ++iy) {
        if (!Occupied(ix, iy)) continue;
        if (!Occupied(ix - 1, iy) || !Occupied(ix + 1, iy) || !Occupied(ix, iy - 1) ||
            !Occupied(ix, iy + 1)) {
          out.push_back(Centre(ix, iy));
        }
      }
    }
    return out;
  }
  // First and last occupied sample along the line p0 + t d (unit d) inside
  // the raster, stepping half a cell; false when the line meets no cell.
  bool ChordExtremes(const Eigen::Vector2d& p0, const Eigen::Vector2d& d, Eigen::Vector2d* a,
                     Eigen::Vector2d* b) const {
    double t0 = -INFINITY, t1 = INFINITY;
    const double lo[2] = {-hx_, -hy_}, hi[2] = {hx_, hy_};
    for (int c = 0; c < 2; ++c) {
      if (std::abs(d[c]) < 1e-15) {
        if (p0[c] < lo[c] || p0[c] > hi[c]) return false;
        continue;
      }
      double ta = (lo[c] - p0[c]) / d[c], tb = (hi[c] - p0[c]) / d[c];
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
    }
    if (!(t0 <= t1)) return false;
    bool found = false;
    for (double t = t0; t <= t1; t += 0.5 * cell_) {
      const Eigen::Vector2d p = p0 + t * d;
      if (!Occupied(Cx(p.x()), Cy(p.y()))) continue;
      if (!found) *a = p;
      *b = p;
      found = true;
    }
    return found;
  }

 private:
  size_t Index(int ix, int iy) const { return static_cast<size_t>(ix) * ny_ + iy; }
  double hx_, hy_, cell_;
  int nx_ = 1, ny_ = 1;
  std::vector<unsigned char> occ_;
};

struct EndPoint {
  Eigen::Vector2d p;
  int edge;
};

void InsertSorted(std::vector<Eigen::Vector2d>* v, const Eigen::Vector2d& p) {
  v->insert(std::lower_bound(v->begin(), v->end(), p, LexLess), p);
}

}  // namespace

bool ProjectionCutOptions::IsValid(std::string* error) const {
  auto fail = [&](const char* m) {
    if (error) *error = m;
    return false;
  };
  if (grid_cells < 2) return fail("cut.grid_cells must be >= 2");
  if (max_grid_cells < grid_cells) return fail("cut.max_grid_cells must be >= cut.grid_cells");
  if (candidates_per_hull < 4) return fail("cut.candidates_per_hull must be >= 4");
  if (points_per_bridge < 2) return fail("cut.points_per_bridge must be >= 2");
  if (!(min_cell_spacing >= 0.0)) return fail("cut.min_cell_spacing must be >= 0");
  if (!(bridge_empty_fraction > 0.0 && bridge_empty_fraction <= 1.0)) {
    return fail("cut.bridge_empty_fraction must be in (0, 1]");
  }
  return true;
}

double ProjectionCut::SignedDistance(const Eigen::Vector3d& q_B) const {
  const int i = (dropped_axis + 1) % 3, j = (dropped_axis + 2) % 3;
  return normal.dot(Eigen::Vector2d(q_B[i], q_B[j]) - point);
}

std::optional<ProjectionCut> FindProjectionCut(const Eigen::Matrix3Xd& points_B,
                                               const Eigen::Vector3d& half_extents, int k,
                                               const ProjectionCutOptions& options) {
  KG_CHECK_ARG(k >= 0 && k < 3, "axis k must be 0, 1 or 2, got ", k);
  const int i = (k + 1) % 3, j = (k + 2) % 3;
  const double hx = half_extents[i], hy = half_extents[j];
  const double longest = 2.0 * half_extents.maxCoeff();
  if (hx <= 0.0 || hy <= 0.0 || points_B.cols() < 3) return std::nullopt;
  const double spacing_cell = options.min_cell_spacing * std::sqrt(4.0 * hx * hy / points_B.cols());
  const double cell = std::max({2.0 * half_extents.minCoeff() / options.grid_cells,
                                longest / options.max_grid_cells, spacing_cell});

  std::vector<Eigen::Vector2d> projected(points_B.cols());
  for (Eigen::Index n = 0; n < points_B.cols(); ++n)
    projected[n] = Eigen::Vector2d(points_B(i, n), points_B(j, n));
  const Raster raster(projected, hx, hy, cell);
  const std::vector<Eigen::Vector2d> boundary = raster.BoundaryCells();
  const std::vector<Eigen::Vector2d> hull = ConvexHullOfSorted(boundary);
  if (hull.size() < 3) return std::nullopt;
  const double hull_area = PolygonArea(hull);
  const int h = static_cast<int>(hull.size());

  // Hull edges: which bridge a concavity, and the cut end points along them.
  double perimeter = 0.0;
  for (int e = 0; e < h; ++e) perimeter += (hull[(e + 1) % h] - hull[e]).norm();
  const double end_spacing = perimeter / options.candidates_per_hull;
  // End points: evenly along the perimeter, plus the corners of long edges
  // (the many short edges of a rasterised curve contribute none).
  std::vector<EndPoint> ends, bridge_ends;
  double walked = 0.0, next = 0.0;
  for (int e = 0; e < h; ++e) {
    const Eigen::Vector2d a = hull[e], b = hull[(e + 1) % h];
    const double len = (b - a).norm();
    if (len >= 3.0 * cell) ends.push_back({a, e});
    for (; next < walked + len; next += end_spacing)
      ends.push_back({a + ((next - walked) / len) * (b - a), e});
    walked += len;
    if (len < 3.0 * cell) continue;
    const int samples = static_cast<int>(std::ceil(len / cell));
    int empty = 0;
    for (int s = 1; s < samples; ++s) {
      if (!raster.OccupiedNear(a + (static_cast<double>(s) / samples) * (b - a))) ++empty;
    }
    if (empty < options.bridge_empty_fraction * (samples - 1)) continue;
    for (int s = 0; s < options.points_per_bridge; ++s) {
      bridge_ends.push_back(
          {a + (static_cast<double>(s) / (options.points_per_bridge - 1)) * (b - a), e});
    }
  }
  if (bridge_ends.empty()) return std::nullopt;

  std::optional<ProjectionCut> best;
  std::vector<Eigen::Vector2d> left, right;
  left.reserve(boundary.size() + 2);
  right.reserve(boundary.size() + 2);
  for (const EndPoint& b : bridge_ends) {
    for (const EndPoint& c : ends) {
      if (c.edge == b.edge || (c.p - b.p).norm() < 2.0 * cell) continue;
      const Eigen::Vector2d d = (c.p - b.p).normalized();
      const Eigen::Vector2d n(-d.y(), d.x());
      const double offset = n.dot(b.p);
      left.clear();
      right.clear();
      for (const auto& p : boundary) (n.dot(p) < offset ? left : right).push_back(p);
      Eigen::Vector2d ca, cb;
      if (raster.ChordExtremes(b.p, d, &ca, &cb)) {
        for (auto* side : {&left, &right}) {
          InsertSorted(side, ca);
          InsertSorted(side, cb);
        }
      }
      if (left.size() < 3 || right.size() < 3) continue;
      const double cost = PolygonArea(ConvexHullOfSorted(left)) +
                          PolygonArea(ConvexHullOfSorted(right)) - hull_area;
      if (cost < 0.0 && (!best || cost < best->cost)) {
        best = ProjectionCut{k, b.p, n, cost, hull_area};
      }
    }
  }
  return best;
}

}  // namespace kg
