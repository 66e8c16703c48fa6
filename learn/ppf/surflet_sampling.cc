#include "learn/ppf/surflet_sampling.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

#include "runtime/common/error.h"

namespace kg {

double MeshDiameter(const TriangleMesh& mesh) {
  KG_CHECK_ARG(mesh.num_vertices() > 0, "mesh has no vertices");
  constexpr Eigen::Index kMaxExact = 8000;
  std::vector<Eigen::Index> ids(mesh.num_vertices());
  std::iota(ids.begin(), ids.end(), 0);
  if (mesh.num_vertices() > kMaxExact) {
    const Eigen::Vector3d centre = BoundingBox(mesh).center();
    std::nth_element(ids.begin(), ids.begin() + kMaxExact, ids.end(),
                     [&](Eigen::Index a, Eigen::Index b) {
                       return (mesh.vertices.col(a) - centre).squaredNorm() >
                              (mesh.vertices.col(b) - centre).squaredNorm();
                     });
    ids.resize(kMaxExact);
  }
  double best2 = 0;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const Eigen::Vector3d a = mesh.vertices.col(ids[i]);
    for (std::size_t j = i + 1; j < ids.size(); ++j)
      best2 = std::max(best2, (mesh.vertices.col(ids[j]) - a).squaredNorm());
  }
  return std::sqrt(best2);
}

Surflets ThinSurflets(const Surflets& dense, double step, double normal_angle, std::mt19937& rng) {
  KG_CHECK_ARG(step > 0 && std::isfinite(step), "step must be positive, got ", step);
  std::vector<Eigen::Index> order(dense.size());
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  if (dense.empty()) return {};

  const Eigen::Vector3d lo = dense.points.rowwise().minCoeff();
  const auto cell_of = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d c = ((p - lo) / step).array().floor();
    return Eigen::Vector3i(static_cast<int>(c.x()), static_cast<int>(c.y()),
                           static_cast<int>(c.z()));
  };
  const auto hash = [](const Eigen::Vector3i& c) {
    return (static_cast<std::uint64_t>(c.x() + 1) & 0x1FFFFF) |
           ((static_cast<std::uint64_t>(c.y() + 1) & 0x1FFFFF) << 21) |
           ((static_cast<std::uint64_t>(c.z() + 1) & 0x1FFFFF) << 42);
  };
  std::unordered_map<std::uint64_t, std::vector<Eigen::Index>> grid;
  std::vector<Eigen::Index> kept;
  const double step2 = step * step;
  const double cos_normal = std::cos(normal_angle);
  for (Eigen::Index i : order) {
    const Eigen::Vector3d p = dense.points.col(i);
    const Eigen::Vector3d n = dense.normals.col(i);
    const Eigen::Vector3i c = cell_of(p);
    bool covered = false;
    for (int dz = -1; dz <= 1 && !covered; ++dz) {
      for (int dy = -1; dy <= 1 && !covered; ++dy) {
        for (int dx = -1; dx <= 1 && !covered; ++dx) {
          const auto it = grid.find(hash(c + Eigen::Vector3i(dx, dy, dz)));
          if (it == grid.end()) continue;
          for (Eigen::Index k : it->second) {
            if ((dense.points.col(k) - p).squaredNorm() < step2 &&
                dense.normals.col(k).dot(n) > cos_normal) {
              covered = true;
              break;
            }
          }
        }
      }
    }
    if (covered) continue;
    grid[hash(c)].push_back(i);
    kept.push_back(i);
  }
  std::sort(kept.begin(), kept.end());
  Surflets out;
  out.resize(static_cast<Eigen::Index>(kept.size()));
  for (std::size_t k = 0; k < kept.size(); ++k) {
    out.points.col(k) = dense.points.col(kept[k]);
    out.normals.col(k) = dense.normals.col(kept[k]);
  }
  return out;
}

Surflets SampleSurfletsEvenly(const TriangleMesh& mesh, double step, double normal_angle,
                              std::mt19937& rng, double density) {
  KG_CHECK_ARG(!mesh.empty(), "mesh has no faces");
  KG_CHECK_ARG(step > 0 && std::isfinite(step), "step must be positive, got ", step);
  KG_CHECK_ARG(density >= 1, "density must be >= 1, got ", density);
  const double area = SurfaceArea(mesh);
  const auto dense_count =
      static_cast<Eigen::Index>(std::ceil(density * area / (step * step))) + 16;
  return ThinSurflets(SampleSurface(mesh, dense_count, rng), step, normal_angle, rng);
}

}  // namespace kg
