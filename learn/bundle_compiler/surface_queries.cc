#include "learn/bundle_compiler/surface_queries.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "runtime/common/error.h"

namespace kg {
namespace {

using K = CGAL::Simple_cartesian<double>;
using Triangles = std::vector<K::Triangle_3>;
using Primitive = CGAL::AABB_triangle_primitive<K, Triangles::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

K::Point_3 ToCgal(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }

}  // namespace

struct SurfaceQueries::Impl {
  Triangles triangles;
  Tree tree;
};

SurfaceQueries::SurfaceQueries(const TriangleMesh& mesh) : impl_(std::make_unique<Impl>()) {
  impl_->triangles.reserve(mesh.num_faces());
  const double area_eps = 1e-14;  // square metres: as AnalyzeTopology's degenerate faces
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f) {
    if (0.5 * mesh.face_cross(f).norm() <= area_eps) continue;
    impl_->triangles.emplace_back(ToCgal(mesh.corner(f, 0)), ToCgal(mesh.corner(f, 1)),
                                  ToCgal(mesh.corner(f, 2)));
  }
  KG_CHECK_ARG(!impl_->triangles.empty(), "mesh: no face with area");
  impl_->tree.insert(impl_->triangles.cbegin(), impl_->triangles.cend());
  impl_->tree.build();
  impl_->tree.accelerate_distance_queries();
}

SurfaceQueries::~SurfaceQueries() = default;

double SurfaceQueries::Distance(const Eigen::Vector3d& p) const {
  return std::sqrt(impl_->tree.squared_distance(ToCgal(p)));
}

Eigen::Vector3d SurfaceQueries::ClosestPoint(const Eigen::Vector3d& p) const {
  const K::Point_3 q = impl_->tree.closest_point(ToCgal(p));
  return {q.x(), q.y(), q.z()};
}

bool SurfaceQueries::IsInside(const Eigen::Vector3d& p) const {
  // Directions off every axis and diagonal, so that rays from grid-like
  // points rarely graze an edge of an axis-aligned or revolved mesh.
  static const std::array<K::Vector_3, 3> kDirections = {K::Vector_3(0.5773, 0.5871, 0.5676),
                                                         K::Vector_3(-0.6350, 0.2212, -0.7402),
                                                         K::Vector_3(0.1398, -0.9432, 0.3013)};
  int odd = 0;
  for (const K::Vector_3& d : kDirections) {
    const K::Ray_3 ray(ToCgal(p), d);
    odd += impl_->tree.number_of_intersected_primitives(ray) % 2;
  }
  return odd >= 2;
}

SurfaceQueries::Crossing SurfaceQueries::FirstCrossing(const Eigen::Vector3d& p,
                                                       const Eigen::Vector3d& d,
                                                       double t_near) const {
  const Eigen::Vector3d start = p + t_near * d;
  const K::Vector_3 dir(d.x(), d.y(), d.z());
  const auto hit = impl_->tree.first_intersection(K::Ray_3(ToCgal(start), dir));
  Crossing out;
  if (!hit) {
    out.t = std::numeric_limits<double>::infinity();
    return out;
  }
  out.t = t_near;  // a ray running along a face from its start
  if (const K::Point_3* q = boost::get<K::Point_3>(&hit->first))
    out.t += (Eigen::Vector3d(q->x(), q->y(), q->z()) - start).norm();
  out.exiting = hit->second->supporting_plane().orthogonal_vector() * dir > 0;
  return out;
}

double SurfaceQueries::OutsideDistance(const Eigen::Vector3d& p) const {
  return std::max(0.0, SignedDistance(p));
}

double SurfaceQueries::SignedDistance(const Eigen::Vector3d& p) const {
  const K::Point_3 q = ToCgal(p);
  const auto [nearest, face] = impl_->tree.closest_point_and_primitive(q);
  const K::Vector_3 away = q - nearest;
  const double d2 = away.squared_length();
  if (d2 == 0.0) return 0.0;
  const K::Vector_3 normal = face->supporting_plane().orthogonal_vector();
  const double along = away * normal;
  const double d = std::sqrt(d2);
  // Within 2.6 deg of the normal: the nearest point is inside the face.
  constexpr double kCos2 = 0.999 * 0.999;
  if (along * along >= kCos2 * d2 * normal.squared_length()) return along > 0 ? d : -d;
  return IsInside(p) ? -d : d;
}

}  // namespace kg
