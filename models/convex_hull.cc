#include "models/convex_hull.h"

#include <array>
#include <cassert>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "runtime/common/error.h"

namespace kg {
namespace {

struct Face {
  std::array<int, 3> v;
  Eigen::Vector3d normal;  // unit, outward
  double offset = 0.0;     // normal . x = offset on the plane
  bool alive = true;
};

std::uint64_t DirectedKey(int a, int b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
         static_cast<std::uint32_t>(b);
}

class HullBuilder {
 public:
  HullBuilder(const Eigen::Matrix3Xd& p, double eps) : p_(p), eps_(eps) {}

  void AddFace(int a, int b, int c) {
    Face f;
    f.v = {a, b, c};
    f.normal = (p_.col(b) - p_.col(a)).cross(p_.col(c) - p_.col(a)).normalized();
    f.offset = f.normal.dot(p_.col(a));
    const int id = static_cast<int>(faces_.size());
    faces_.push_back(f);
    for (int k = 0; k < 3; ++k) edges_[DirectedKey(f.v[k], f.v[(k + 1) % 3])] = id;
  }

  double Distance(const Face& f, int i) const { return f.normal.dot(p_.col(i)) - f.offset; }

  // Adds point i; returns false when it is inside (or on) the current hull.
  bool Insert(int i) {
    int best = -1;
    double best_d = eps_;
    for (int f = 0; f < static_cast<int>(faces_.size()); ++f) {
      if (!faces_[f].alive) continue;
      const double d = Distance(faces_[f], i);
      if (d > best_d) {
        best_d = d;
        best = f;
      }
    }
    if (best < 0) return false;
    // Visible faces, grown as one connected region from the farthest one.
    std::vector<int> visible{best};
    std::vector<char> seen(faces_.size(), 0);
    seen[best] = 1;
    for (size_t q = 0; q < visible.size(); ++q) {
      const Face& f = faces_[visible[q]];
      for (int k = 0; k < 3; ++k) {
        const int nb = edges_.at(DirectedKey(f.v[(k + 1) % 3], f.v[k]));
        if (!seen[nb] && Distance(faces_[nb], i) > eps_) {
          seen[nb] = 1;
          visible.push_back(nb);
        }
      }
    }
    std::vector<std::array<int, 2>> horizon;
    for (int fid : visible) {
      const Face& f = faces_[fid];
      for (int k = 0; k < 3; ++k) {
        const int a = f.v[k], b = f.v[(k + 1) % 3];
        if (!seen[edges_.at(DirectedKey(b, a))]) horizon.push_back({a, b});
      }
    }
    for (int fid : visible) {
      faces_[fid].alive = false;
      const Face& f = faces_[fid];
      for (int k = 0; k < 3; ++k) edges_.erase(DirectedKey(f.v[k], f.v[(k + 1) % 3]));
    }
    for (const auto& e : horizon) AddFace(e[0], e[1], i);
    return true;
  }

  TriangleMesh Extract() const {
    std::vector<int> remap(p_.cols(), -1);
    std::vector<int> order;
    std::vector<std::array<int, 3>> tris;
    for (const Face& f : faces_) {
      if (!f.alive) continue;
      std::array<int, 3> t{};
      for (int k = 0; k < 3; ++k) {
        if (remap[f.v[k]] < 0) {
          remap[f.v[k]] = static_cast<int>(order.size());
          order.push_back(f.v[k]);
        }
        t[k] = remap[f.v[k]];
      }
      tris.push_back(t);
    }
    TriangleMesh mesh;
    mesh.vertices.resize(3, static_cast<Eigen::Index>(order.size()));
    for (size_t k = 0; k < order.size(); ++k)
      mesh.vertices.col(static_cast<Eigen::Index>(k)) = p_.col(order[k]);
    mesh.faces.resize(3, static_cast<Eigen::Index>(tris.size()));
    for (size_t k = 0; k < tris.size(); ++k) {
      mesh.faces.col(static_cast<Eigen::Index>(k)) << tris[k][0], tris[k][1], tris[k][2];
    }
    return mesh;
  }

  const std::vector<Face>& faces() const { return faces_; }

 private:
  const Eigen::Matrix3Xd& p_;
  double eps_;
  std::vector<Face> faces_;
  std::unordered_map<std::uint64_t, int> edges_;
};

}  // namespace

TriangleMesh ConvexHull(const Eigen::Matrix3Xd& points) {
  const int n = static_cast<int>(points.cols());
  KG_CHECK_ARG(n >= 4, "need at least 4 points, got ", n);
  KG_CHECK_ARG(points.allFinite(), "points must be finite");
  const double scale = (points.rowwise().maxCoeff() - points.rowwise().minCoeff()).norm();
  const double eps = 1e-9 * scale;

  // Initial tetrahedron from extreme points.
  int i0 = 0;
  for (int i = 1; i < n; ++i) {
    if (points(0, i) < points(0, i0)) i0 = i;
  }
  const auto farthest = [&](auto dist) {
    int best = -1;
    double best_d = -1.0;
    for (int i = 0; i < n; ++i) {
      const double d = dist(points.col(i));
      if (d > best_d) {
        best_d = d;
        best = i;
      }
    }
    return std::make_pair(best, best_d);
  };
  const Eigen::Vector3d a = points.col(i0);
  const auto [i1, d1] = farthest([&](const Eigen::Vector3d& q) { return (q - a).norm(); });
  KG_CHECK_ARG(d1 > eps, "all points coincide");
  const Eigen::Vector3d ab = (points.col(i1) - a).normalized();
  const auto [i2, d2] = farthest([&](const Eigen::Vector3d& q) { return ab.cross(q - a).norm(); });
  KG_CHECK_ARG(d2 > eps, "points are collinear");
  const Eigen::Vector3d nrm = ab.cross(points.col(i2) - a).normalized();
  const auto [i3, d3] =
      farthest([&](const Eigen::Vector3d& q) { return std::abs(nrm.dot(q - a)); });
  KG_CHECK_ARG(d3 > eps, "points are coplanar");

  HullBuilder hull(points, eps);
  if (nrm.dot(points.col(i3) - a) < 0.0) {
    hull.AddFace(i0, i1, i2);
    hull.AddFace(i0, i3, i1);
    hull.AddFace(i1, i3, i2);
    hull.AddFace(i2, i3, i0);
  } else {
    hull.AddFace(i0, i2, i1);
    hull.AddFace(i0, i1, i3);
    hull.AddFace(i1, i2, i3);
    hull.AddFace(i2, i0, i3);
  }
  for (int i = 0; i < n; ++i) {
    if (i != i0 && i != i1 && i != i2 && i != i3) hull.Insert(i);
  }
#ifndef NDEBUG
  for (const Face& f : hull.faces()) {
    if (!f.alive) continue;
    for (int i = 0; i < n; ++i) assert(hull.Distance(f, i) <= 10 * eps);
  }
#endif
  return hull.Extract();
}

}  // namespace kg
