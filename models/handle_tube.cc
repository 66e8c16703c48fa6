#include "models/handle_tube.h"

#include <cmath>

#include "runtime/common/error.h"

namespace kg {
namespace {

struct LoopVertex {
  int i = 0;  // profile row
  int j = 0;  // angle index (may be negative)
};

// Boundary of the block around (row, theta = 0), counter-clockwise seen from
// +x in the (y, z) plane: bottom row, right column, top row, left column.
std::vector<LoopVertex> BlockLoop(int row, int half_rows, int half_columns) {
  std::vector<LoopVertex> loop;
  for (int j = -half_columns; j < half_columns; ++j) loop.push_back({row - half_rows, j});
  for (int i = row - half_rows; i < row + half_rows; ++i) loop.push_back({i, half_columns});
  for (int j = half_columns; j > -half_columns; --j) loop.push_back({row + half_rows, j});
  for (int i = row + half_rows; i > row - half_rows; --i) loop.push_back({i, -half_columns});
  return loop;
}

void CheckSpec(const HandleTubeSpec& s) {
  KG_CHECK_ARG(s.half_rows >= 1 && s.half_columns >= 1, "half_rows and half_columns must be >= 1");
  KG_CHECK_ARG(s.segments >= 2, "segments must be >= 2, got ", s.segments);
  KG_CHECK_ARG(s.reach > 0.0, "reach must be positive, got ", s.reach);
  KG_CHECK_ARG(s.upper_row - s.half_rows > s.lower_row + s.half_rows,
               "the two attachment blocks overlap (rows ", s.lower_row, " and ", s.upper_row, ")");
}

// Length of the half ellipse (a sin t, -b cos t), t in [0, pi], by Simpson's rule.
double HalfEllipseLength(double a, double b) {
  const int n = 4096;
  const auto f = [&](double t) { return std::hypot(a * std::cos(t), b * std::sin(t)); };
  double sum = f(0.0) + f(M_PI);
  for (int k = 1; k < n; ++k) sum += (k % 2 ? 4.0 : 2.0) * f(M_PI * k / n);
  return sum * (M_PI / n) / 3.0;
}

}  // namespace

std::vector<GridQuad> HandleHoleQuads(const HandleTubeSpec& spec, int num_angles) {
  CheckSpec(spec);
  KG_CHECK_ARG(2 * spec.half_columns < num_angles, "handle block is wider than the wall");
  std::vector<GridQuad> quads;
  for (int row : {spec.lower_row, spec.upper_row}) {
    for (int i = row - spec.half_rows; i < row + spec.half_rows; ++i) {
      for (int j = -spec.half_columns; j < spec.half_columns; ++j) {
        quads.push_back({i, (j + num_angles) % num_angles});
      }
    }
  }
  return quads;
}

HandleTube AddHandleTube(const HandleTubeSpec& spec, RevolutionMesh* body) {
  CheckSpec(spec);
  KG_CHECK_ARG(body != nullptr, "body must not be null");
  KG_CHECK_ARG(spec.lower_row - spec.half_rows >= 1 &&
                   spec.upper_row + spec.half_rows + 1 < body->num_profile_points,
               "handle rows must stay off the poles");
  TriangleMesh& mesh = body->mesh;
  const auto r_of = [&](int i) { return mesh.vertices(0, body->VertexIndex(i, 0)); };
  const auto z_of = [&](int i) { return mesh.vertices(2, body->VertexIndex(i, 0)); };
  const double R = r_of(spec.lower_row);
  const double z_low = z_of(spec.lower_row), z_up = z_of(spec.upper_row);
  for (int k = -spec.half_rows; k <= spec.half_rows; ++k) {
    KG_CHECK_ARG(std::abs(r_of(spec.lower_row + k) - R) < 1e-12 &&
                     std::abs(r_of(spec.upper_row + k) - R) < 1e-12,
                 "handle rows must lie on one vertical wall of radius ", R);
    KG_CHECK_ARG(
        std::abs((z_of(spec.lower_row + k) - z_low) + (z_of(spec.upper_row - k) - z_up)) < 1e-12,
        "row spacing around the two attachments must mirror each other");
  }
  const double a = spec.reach, b = 0.5 * (z_up - z_low), z_c = 0.5 * (z_up + z_low);
  const double h = z_of(spec.lower_row + spec.half_rows) - z_low;
  const double s = R * std::sin(2.0 * M_PI * spec.half_columns / body->num_angles);
  KG_CHECK_ARG(h < std::min(a * a / b, b * b / a), "handle section half-height ", h,
               " m exceeds the centre line's curvature radius");

  const std::vector<LoopVertex> loop = BlockLoop(spec.lower_row, spec.half_rows, spec.half_columns);
  const int n_ring = static_cast<int>(loop.size());
  HandleTube out;
  out.rings.resize(spec.segments + 1);
  std::vector<Eigen::Vector2d> uv(n_ring);  // section coordinates: u along y, v along the normal
  for (int m = 0; m < n_ring; ++m) {
    const int idx = body->VertexIndex(loop[m].i, loop[m].j);
    uv[m] = Eigen::Vector2d(mesh.vertices(1, idx), mesh.vertices(2, idx) - z_low);
    out.rings.front().push_back(idx);
    // The centre line arrives from above going inward, so v maps to -z there.
    out.rings.back().push_back(
        body->VertexIndex(spec.upper_row - (loop[m].i - spec.lower_row), loop[m].j));
  }

  const Eigen::Index v0 = mesh.num_vertices();
  mesh.vertices.conservativeResize(3, v0 + static_cast<Eigen::Index>(spec.segments - 1) * n_ring);
  Eigen::Index next = v0;
  for (int k = 1; k < spec.segments; ++k) {
    const double t = M_PI * k / spec.segments;
    const Eigen::Vector3d p(R + a * std::sin(t), 0.0, z_c - b * std::cos(t));
    const Eigen::Vector3d tangent =
        Eigen::Vector3d(a * std::cos(t), 0.0, b * std::sin(t)).normalized();
    const Eigen::Vector3d normal(-tangent.z(), 0.0, tangent.x());
    for (int m = 0; m < n_ring; ++m) {
      mesh.vertices.col(next) = p + uv[m].x() * Eigen::Vector3d::UnitY() + uv[m].y() * normal;
      out.rings[k].push_back(static_cast<int>(next++));
    }
  }

  const Eigen::Index f0 = mesh.num_faces();
  mesh.faces.conservativeResize(3, f0 + 2 * static_cast<Eigen::Index>(spec.segments) * n_ring);
  Eigen::Index f = f0;
  for (int k = 0; k < spec.segments; ++k) {
    for (int m = 0; m < n_ring; ++m) {
      const int A = out.rings[k][m], B = out.rings[k][(m + 1) % n_ring];
      const int C = out.rings[k + 1][(m + 1) % n_ring], D = out.rings[k + 1][m];
      mesh.faces.col(f++) << A, B, C;
      mesh.faces.col(f++) << A, C, D;
    }
  }

  // Sliver between the cylinder r = R and the plane x = R over the section, per end.
  const double sliver =
      2.0 * h * (2.0 * s * R - (s * std::sqrt(R * R - s * s) + R * R * std::asin(s / R)));
  out.analytic_volume = (2.0 * s) * (2.0 * h) * HalfEllipseLength(a, b) + 2.0 * sliver;
  return out;
}

}  // namespace kg
