#pragma once
// 2-D convex hulls and minimum-area enclosing rectangles, used by the
// minimum-volume box and by BADGr's cut search. Coordinates are in whatever
// plane the caller projects onto; units follow the input.

#include <Eigen/Core>
#include <vector>

namespace kg {

// Convex hull of points already sorted lexicographically by (x, y), by
// Andrew's monotone chain in O(N): vertices counter-clockwise, no collinear
// vertices, the first vertex not repeated. Fewer than 3 distinct points give
// the distinct points themselves.
std::vector<Eigen::Vector2d> ConvexHullOfSorted(const std::vector<Eigen::Vector2d>& sorted);

// Convex hull of arbitrary points (sorts a copy first), O(N log N).
std::vector<Eigen::Vector2d> ConvexHull(std::vector<Eigen::Vector2d> points);

// Area of a simple polygon given counter-clockwise (shoelace), square units.
double PolygonArea(const std::vector<Eigen::Vector2d>& polygon);

// A rectangle in the plane: centre, unit direction of its first side, half sizes.
struct Rectangle2d {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  Eigen::Vector2d axis_u = Eigen::Vector2d::UnitX();  // unit; the second side is perp(axis_u)
  Eigen::Vector2d half_extents = Eigen::Vector2d::Zero();
  double area() const { return 4.0 * half_extents.prod(); }
};

// The minimum-area rectangle enclosing a convex polygon (counter-clockwise,
// as ConvexHull returns), by rotating calipers: exact, O(H). One or two
// vertices give a degenerate rectangle. Throws kg::ArgumentError when empty.
Rectangle2d MinAreaRectangle(const std::vector<Eigen::Vector2d>& hull);

}  // namespace kg
