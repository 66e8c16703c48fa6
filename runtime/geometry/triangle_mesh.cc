#include "runtime/geometry/triangle_mesh.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

#include "runtime/common/error.h"

namespace kg {

Eigen::Vector3d TriangleMesh::face_cross(Eigen::Index f) const {
  const Eigen::Vector3d a = corner(f, 0);
  return (corner(f, 1) - a).cross(corner(f, 2) - a);
}

namespace {

std::uint64_t EdgeKey(int a, int b) {
  const auto lo = static_cast<std::uint64_t>(std::min(a, b));
  const auto hi = static_cast<std::uint64_t>(std::max(a, b));
  return (hi << 32) | lo;
}

int FindRoot(std::vector<int>& parent, int i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

}  // namespace

MeshTopology AnalyzeTopology(const TriangleMesh& mesh, double area_eps) {
  MeshTopology t;
  t.triangles = mesh.num_faces();
  t.vertices = mesh.num_vertices();
  struct EdgeUse {
    int count = 0;
    int forward = 0;  // uses as (lo -> hi)
    int first_face = -1;
  };
  std::unordered_map<std::uint64_t, EdgeUse> edges;
  edges.reserve(static_cast<size_t>(mesh.num_faces()) * 2);
  std::vector<int> parent(mesh.num_faces());
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<char> used(mesh.num_vertices(), 0);
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f) {
    const int i0 = mesh.faces(0, f), i1 = mesh.faces(1, f), i2 = mesh.faces(2, f);
    if (i0 < 0 || i1 < 0 || i2 < 0 || i0 >= mesh.num_vertices() || i1 >= mesh.num_vertices() ||
        i2 >= mesh.num_vertices()) {
      throw ArgumentError("AnalyzeTopology: face " + std::to_string(f) +
                          " has a vertex index out of range");
    }
    used[i0] = used[i1] = used[i2] = 1;
    if (i0 == i1 || i1 == i2 || i0 == i2 || 0.5 * mesh.face_cross(f).norm() < area_eps)
      ++t.degenerate_faces;
    const int idx[3] = {i0, i1, i2};
    for (int k = 0; k < 3; ++k) {
      const int a = idx[k], b = idx[(k + 1) % 3];
      if (a == b) continue;
      EdgeUse& e = edges[EdgeKey(a, b)];
      ++e.count;
      if (a < b) ++e.forward;
      if (e.first_face < 0) {
        e.first_face = static_cast<int>(f);
      } else {
        parent[FindRoot(parent, static_cast<int>(f))] = FindRoot(parent, e.first_face);
      }
    }
  }
  for (const auto& [key, e] : edges) {
    if (e.count == 1) ++t.boundary_edges;
    if (e.count > 2) ++t.non_manifold_edges;
    if (e.count == 2 && e.forward != 1) ++t.misoriented_edges;
  }
  t.unused_vertices = std::count(used.begin(), used.end(), 0);
  for (int f = 0; f < static_cast<int>(mesh.num_faces()); ++f) {
    if (FindRoot(parent, f) == f) ++t.components;
  }
  return t;
}

double SignedVolume(const TriangleMesh& mesh) {
  double v = 0.0;
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f) {
    v += mesh.corner(f, 0).dot(mesh.corner(f, 1).cross(mesh.corner(f, 2)));
  }
  return v / 6.0;
}

double SurfaceArea(const TriangleMesh& mesh) {
  double a = 0.0;
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f) a += 0.5 * mesh.face_cross(f).norm();
  return a;
}

Eigen::AlignedBox3d BoundingBox(const TriangleMesh& mesh) {
  Eigen::AlignedBox3d box;
  for (Eigen::Index i = 0; i < mesh.num_vertices(); ++i) box.extend(mesh.vertices.col(i));
  return box;
}

double BoundingDiagonal(const TriangleMesh& mesh) {
  const Eigen::AlignedBox3d box = BoundingBox(mesh);
  return box.isEmpty() ? 0.0 : box.diagonal().norm();
}

TriangleMesh Transformed(const TriangleMesh& mesh_B, const Pose& X_AB) {
  TriangleMesh out = mesh_B;
  out.vertices = X_AB * mesh_B.vertices;
  return out;
}

TriangleMesh Merge(const std::vector<TriangleMesh>& meshes) {
  Eigen::Index nv = 0, nf = 0;
  for (const auto& m : meshes) {
    nv += m.num_vertices();
    nf += m.num_faces();
  }
  TriangleMesh out;
  out.vertices.resize(3, nv);
  out.faces.resize(3, nf);
  Eigen::Index ov = 0, of = 0;
  for (const auto& m : meshes) {
    out.vertices.middleCols(ov, m.num_vertices()) = m.vertices;
    out.faces.middleCols(of, m.num_faces()) = m.faces.array() + static_cast<int>(ov);
    ov += m.num_vertices();
    of += m.num_faces();
  }
  return out;
}

TriangleMesh Scaled(const TriangleMesh& mesh, double factor) {
  TriangleMesh out = mesh;
  out.vertices *= factor;
  return out;
}

double WindingNumber(const TriangleMesh& mesh, const Eigen::Vector3d& p) {
  // Van Oosterom & Strackee solid angle per triangle.
  double total = 0.0;
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f) {
    const Eigen::Vector3d a = mesh.corner(f, 0) - p;
    const Eigen::Vector3d b = mesh.corner(f, 1) - p;
    const Eigen::Vector3d c = mesh.corner(f, 2) - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double det = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    total += 2.0 * std::atan2(det, den);
  }
  return total / (4.0 * M_PI);
}

Surflets SampleSurface(const TriangleMesh& mesh, Eigen::Index n, std::mt19937& rng) {
  KG_CHECK_ARG(!mesh.empty(), "mesh has no faces");
  KG_CHECK_ARG(n >= 0, "n must be non-negative, got ", n);
  std::vector<double> cumulative(mesh.num_faces());
  double sum = 0.0;
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f) {
    sum += 0.5 * mesh.face_cross(f).norm();
    cumulative[f] = sum;
  }
  KG_CHECK_ARG(sum > 0.0, "mesh has zero surface area");
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  Surflets out;
  out.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double r = uni(rng) * sum;
    const auto it = std::lower_bound(cumulative.begin(), cumulative.end(), r);
    const Eigen::Index f = std::min<Eigen::Index>(it - cumulative.begin(), mesh.num_faces() - 1);
    double u = uni(rng), v = uni(rng);
    if (u + v > 1.0) {
      u = 1.0 - u;
      v = 1.0 - v;
    }
    const Eigen::Vector3d a = mesh.corner(f, 0);
    out.points.col(i) = a + u * (mesh.corner(f, 1) - a) + v * (mesh.corner(f, 2) - a);
    out.normals.col(i) = mesh.face_cross(f).normalized();
  }
  return out;
}

}  // namespace kg
