#include "grasp_db/mvbb/convex_hull_2d.h"

#include <algorithm>
#include <cmath>

#include "runtime/common/error.h"

namespace kg {
namespace {

double Cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

Eigen::Vector2d Perp(const Eigen::Vector2d& v) { return Eigen::Vector2d(-v.y(), v.x()); }

}  // namespace

std::vector<Eigen::Vector2d> ConvexHullOfSorted(const std::vector<Eigen::Vector2d>& pts) {
  const size_t n = pts.size();
  if (n < 3) {
    std::vector<Eigen::Vector2d> out;
    for (const auto& p : pts) {
      if (out.empty() || (p - out.back()).squaredNorm() > 0.0) out.push_back(p);
    }
    return out;
  }
  std::vector<Eigen::Vector2d> hull(2 * n);
  size_t k = 0;
  for (size_t i = 0; i < n; ++i) {
    while (k >= 2 && Cross(hull[k - 2], hull[k - 1], pts[i]) <= 0.0) --k;
    hull[k++] = pts[i];
  }
  for (size_t i = n - 1, t = k + 1; i-- > 0;) {
    while (k >= t && Cross(hull[k - 2], hull[k - 1], pts[i]) <= 0.0) --k;
    hull[k++] = pts[i];
  }
  hull.resize(k - 1);
  return hull;
}

std::vector<Eigen::Vector2d> ConvexHull(std::vector<Eigen::Vector2d> points) {
  std::sort(points.begin(), points.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  return ConvexHullOfSorted(points);
}

double PolygonArea(const std::vector<Eigen::Vector2d>& poly) {
  double a = 0.0;
  for (size_t i = 0, n = poly.size(); i < n; ++i) {
    const auto& p = poly[i];
    const auto& q = poly[(i + 1) % n];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

Rectangle2d MinAreaRectangle(const std::vector<Eigen::Vector2d>& hull) {
  KG_CHECK_ARG(!hull.empty(), "hull is empty");
  const size_t n = hull.size();
  Rectangle2d best;
  if (n < 3) {
    best.center = 0.5 * (hull.front() + hull.back());
    const Eigen::Vector2d d = hull.back() - hull.front();
    if (d.norm() > 0.0) best.axis_u = d.normalized();
    best.half_extents = Eigen::Vector2d(0.5 * d.norm(), 0.0);
    return best;
  }
  // For edge i (hull[i] -> hull[i+1], direction u, inward normal v = perp(u))
  // the rectangle flush with the edge is bounded by the vertex farthest along
  // v and the extreme vertices along +u and -u. Going counter-clockwise from
  // the edge these come in the order +u, +v, -u, and each advances
  // monotonically as i goes round the hull. Indices are taken modulo n.
  auto dot_at = [&](size_t j, const Eigen::Vector2d& d) { return hull[j % n].dot(d); };
  size_t right = 1, far = 1, left = 1;
  double best_area = INFINITY;
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d u = (hull[(i + 1) % n] - hull[i]).normalized();
    const Eigen::Vector2d v = Perp(u);
    right = std::max(right, i + 1);
    while (right < i + n && dot_at(right + 1, u) >= dot_at(right, u)) ++right;
    far = std::max(far, right);
    while (far < i + n && dot_at(far + 1, v) >= dot_at(far, v)) ++far;
    left = std::max(left, far);
    while (left < i + n && dot_at(left + 1, u) <= dot_at(left, u)) ++left;
    const double umax = dot_at(right, u), umin = dot_at(left, u);
    const double vmin = hull[i].dot(v), vmax = dot_at(far, v);
    const double area = (umax - umin) * (vmax - vmin);
    if (area < best_area) {
      best_area = area;
      best.axis_u = u;
      best.half_extents = Eigen::Vector2d(0.5 * (umax - umin), 0.5 * (vmax - vmin));
      best.center = 0.5 * (umax + umin) * u + 0.5 * (vmax + vmin) * v;
    }
  }
  return best;
}

}  // namespace kg
