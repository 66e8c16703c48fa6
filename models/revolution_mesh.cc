#include "models/revolution_mesh.h"

#include <cmath>
#include <set>
#include <utility>

#include "runtime/common/error.h"

namespace kg {

int RevolutionMesh::VertexIndex(int i, int j) const {
  const int last = num_profile_points - 1;
  if (i == 0) return 0;
  const int jj = ((j % num_angles) + num_angles) % num_angles;
  if (i == last) return 1 + (last - 1) * num_angles;
  return 1 + (i - 1) * num_angles + jj;
}

RevolutionMesh BuildRevolutionMesh(const Eigen::Matrix2Xd& profile_rz, int num_angles,
                                   const std::vector<GridQuad>& omitted) {
  const int n_points = static_cast<int>(profile_rz.cols());
  KG_CHECK_ARG(n_points >= 3, "profile needs at least 3 points, got ", n_points);
  KG_CHECK_ARG(num_angles >= 3, "num_angles must be >= 3, got ", num_angles);
  KG_CHECK_ARG(profile_rz.allFinite(), "profile has non-finite coordinates");
  KG_CHECK_ARG(profile_rz(0, 0) == 0.0 && profile_rz(0, n_points - 1) == 0.0,
               "profile must start and end on the axis (r = 0)");
  for (int i = 1; i + 1 < n_points; ++i) {
    KG_CHECK_ARG(profile_rz(0, i) > 0.0, "profile point ", i, " must have r > 0, got ",
                 profile_rz(0, i));
  }
  std::set<std::pair<int, int>> skip;
  for (const GridQuad& q : omitted) {
    KG_CHECK_ARG(q.i >= 0 && q.i + 1 < n_points && q.j >= 0 && q.j < num_angles, "omitted quad (",
                 q.i, ", ", q.j, ") is outside the grid");
    skip.insert({q.i, q.j});
  }

  RevolutionMesh out;
  out.num_profile_points = n_points;
  out.num_angles = num_angles;
  const int n_vertices = 2 + (n_points - 2) * num_angles;
  out.mesh.vertices.resize(3, n_vertices);
  out.mesh.vertices.col(0) << 0.0, 0.0, profile_rz(1, 0);
  out.mesh.vertices.col(n_vertices - 1) << 0.0, 0.0, profile_rz(1, n_points - 1);
  for (int i = 1; i + 1 < n_points; ++i) {
    for (int j = 0; j < num_angles; ++j) {
      const double theta = 2.0 * M_PI * j / num_angles;
      out.mesh.vertices.col(out.VertexIndex(i, j)) << profile_rz(0, i) * std::cos(theta),
          profile_rz(0, i) * std::sin(theta), profile_rz(1, i);
    }
  }

  std::vector<Eigen::Vector3i> faces;
  faces.reserve(2 * static_cast<size_t>(n_points) * num_angles);
  for (int i = 0; i + 1 < n_points; ++i) {
    for (int j = 0; j < num_angles; ++j) {
      if (skip.count({i, j})) continue;
      // Counter-clockwise seen from outside: angle grows, then the profile.
      const int a = out.VertexIndex(i, j), b = out.VertexIndex(i, j + 1);
      const int c = out.VertexIndex(i + 1, j + 1), d = out.VertexIndex(i + 1, j);
      if (i == 0) {
        faces.emplace_back(a, c, d);
      } else if (i + 2 == n_points) {
        faces.emplace_back(a, b, c);
      } else {
        faces.emplace_back(a, b, c);
        faces.emplace_back(a, c, d);
      }
    }
  }
  out.mesh.faces.resize(3, static_cast<Eigen::Index>(faces.size()));
  for (size_t f = 0; f < faces.size(); ++f)
    out.mesh.faces.col(static_cast<Eigen::Index>(f)) = faces[f];
  return out;
}

}  // namespace kg
