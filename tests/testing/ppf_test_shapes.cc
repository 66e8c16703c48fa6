#include "tests/testing/ppf_test_shapes.h"

#include <cmath>
#include <random>

namespace kg::testing {

TriangleMesh MakeFrustum(double r0, double r1, double height, int segments) {
  TriangleMesh m;
  m.vertices.resize(3, 2 * segments + 2);
  for (int i = 0; i < segments; ++i) {
    const double a = 2.0 * M_PI * i / segments;
    m.vertices.col(i) << r0 * std::cos(a), r0 * std::sin(a), 0.0;
    m.vertices.col(segments + i) << r1 * std::cos(a), r1 * std::sin(a), height;
  }
  const int bottom = 2 * segments, top = 2 * segments + 1;
  m.vertices.col(bottom) << 0, 0, 0;
  m.vertices.col(top) << 0, 0, height;
  m.faces.resize(3, 4 * segments);
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % segments;
    m.faces.col(4 * i + 0) << i, j, segments + j;
    m.faces.col(4 * i + 1) << i, segments + j, segments + i;
    m.faces.col(4 * i + 2) << bottom, j, i;
    m.faces.col(4 * i + 3) << top, segments + i, segments + j;
  }
  return m;
}

TriangleMesh MakeIrregularPrism() {
  const double degrees[7] = {0, 40, 95, 150, 200, 250, 310};
  const int n = 7;
  const double height = 0.06;
  TriangleMesh m;
  m.vertices.resize(3, 2 * n);
  for (int i = 0; i < n; ++i) {
    const double a = degrees[i] * M_PI / 180.0;
    m.vertices.col(i) << 0.06 * std::cos(a), 0.035 * std::sin(a), 0.0;
    m.vertices.col(n + i) << 0.06 * std::cos(a), 0.035 * std::sin(a), height;
  }
  m.faces.resize(3, 2 * (n - 2) + 2 * n);
  int f = 0;
  for (int i = 1; i + 1 < n; ++i) {
    m.faces.col(f++) << n, n + i, n + i + 1;  // top, counter-clockwise from +z
    m.faces.col(f++) << 0, i + 1, i;          // bottom
  }
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    m.faces.col(f++) << i, j, n + j;
    m.faces.col(f++) << i, n + j, n + i;
  }
  return m;
}

namespace {

// Moller-Trumbore: does the segment from `o` towards `target` hit face f before it?
bool Occluded(const TriangleMesh& mesh, const Eigen::Vector3d& o, const Eigen::Vector3d& target) {
  const Eigen::Vector3d dir = target - o;
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f) {
    const Eigen::Vector3d a = mesh.corner(f, 0), e1 = mesh.corner(f, 1) - a,
                          e2 = mesh.corner(f, 2) - a;
    const Eigen::Vector3d h = dir.cross(e2);
    const double det = e1.dot(h);
    if (std::abs(det) < 1e-14) continue;
    const Eigen::Vector3d s = o - a;
    const double u = s.dot(h) / det;
    if (u < 0 || u > 1) continue;
    const Eigen::Vector3d qv = s.cross(e1);
    const double v = dir.dot(qv) / det;
    if (v < 0 || u + v > 1) continue;
    const double t = e2.dot(qv) / det;
    if (t > 1e-6 && t < 1.0 - 1e-6) return true;
  }
  return false;
}

}  // namespace

Surflets VisibleSurflets(const TriangleMesh& mesh, const Eigen::Vector3d& eye_O, const Pose& X_SO,
                         int samples, unsigned seed) {
  std::mt19937 rng(seed);
  const Surflets dense = SampleSurface(mesh, samples, rng);
  Surflets out;
  out.resize(dense.size());
  Eigen::Index k = 0;
  for (Eigen::Index i = 0; i < dense.size(); ++i) {
    const Eigen::Vector3d p = dense.points.col(i), n = dense.normals.col(i);
    if (n.dot(eye_O - p) <= 0) continue;
    if (Occluded(mesh, eye_O, p + 1e-7 * n)) continue;
    out.points.col(k) = X_SO * p;
    out.normals.col(k) = X_SO.linear() * n;
    ++k;
  }
  out.points.conservativeResize(3, k);
  out.normals.conservativeResize(3, k);
  return out;
}

}  // namespace kg::testing
