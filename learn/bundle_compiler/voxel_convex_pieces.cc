#include "learn/bundle_compiler/voxel_convex_pieces.h"

#include <algorithm>
#include <cmath>

#include "runtime/common/error.h"

namespace kg {
namespace {

// A closed outward box mesh with corners lo and hi.
TriangleMesh BoxMesh(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  TriangleMesh m;
  m.vertices.resize(3, 8);
  for (int i = 0; i < 8; ++i) {
    m.vertices.col(i) = Eigen::Vector3d((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(),
                                        (i & 4) ? hi.z() : lo.z());
  }
  // Two counter-clockwise (seen from outside) triangles per face: -z, +z, -y, +y, -x, +x.
  const int kFaces[12][3] = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                             {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  m.faces.resize(3, 12);
  for (int f = 0; f < 12; ++f) m.faces.col(f) << kFaces[f][0], kFaces[f][1], kFaces[f][2];
  return m;
}

}  // namespace

bool VoxelPiecesOptions::IsValid(std::string* error) const {
  auto fail = [&](const char* why) {
    if (error) *error = why;
    return false;
  };
  if (cells_along_longest < 2) return fail("cells_along_longest must be at least 2");
  if (max_pieces < 1) return fail("max_pieces must be at least 1");
  return true;
}

VoxelPiecesResult VoxelConvexPieces(const TriangleMesh& mesh, const std::string& name,
                                    const VoxelPiecesOptions& options) {
  std::string why;
  KG_CHECK_ARG(options.IsValid(&why), "invalid options: ", why);
  KG_CHECK_ARG(!mesh.empty(), "the mesh of '", name, "' is empty");
  const Eigen::AlignedBox3d box = BoundingBox(mesh);
  const Eigen::Vector3d extent = box.sizes();
  const double h = extent.maxCoeff() / options.cells_along_longest;
  KG_CHECK_ARG(h > 0.0, "the mesh of '", name, "' has zero extent");
  Eigen::Vector3i n;
  for (int k = 0; k < 3; ++k) n[k] = std::max(1, static_cast<int>(std::ceil(extent[k] / h - 1e-9)));
  // Centre the grid on the bounding box.
  const Eigen::Vector3d origin = box.center() - 0.5 * h * n.cast<double>();
  auto index = [&](int x, int y, int z) {
    return (static_cast<size_t>(z) * n.y() + y) * n.x() + x;
  };
  // Inside test per cell centre by signed ray crossings along +z through each
  // column of centres: a face whose outward normal points down is entered
  // (+1), one pointing up is left (-1); a centre is solid where the running
  // sum below it is positive. Column positions are nudged off the grid so
  // rays do not run through mesh edges of symmetric meshes.
  const double nudge = 1.37e-4;
  std::vector<std::vector<std::pair<double, int>>> crossings(static_cast<size_t>(n.x()) * n.y());
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f) {
    const Eigen::Vector3d a = mesh.corner(f, 0), b = mesh.corner(f, 1), c = mesh.corner(f, 2);
    const double nz = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    if (nz == 0.0) continue;  // vertical face: no ray crosses it
    const double lo_x = std::min({a.x(), b.x(), c.x()}), hi_x = std::max({a.x(), b.x(), c.x()});
    const double lo_y = std::min({a.y(), b.y(), c.y()}), hi_y = std::max({a.y(), b.y(), c.y()});
    const int x0 = std::max(0, static_cast<int>(std::floor((lo_x - origin.x()) / h - 0.5 - nudge)));
    const int x1 =
        std::min(n.x() - 1, static_cast<int>(std::ceil((hi_x - origin.x()) / h - 0.5 - nudge)));
    const int y0 = std::max(0, static_cast<int>(std::floor((lo_y - origin.y()) / h - 0.5 - nudge)));
    const int y1 =
        std::min(n.y() - 1, static_cast<int>(std::ceil((hi_y - origin.y()) / h - 0.5 - nudge)));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const double px = origin.x() + h * (x + 0.5 + nudge),
                     py = origin.y() + h * (y + 0.5 + nudge);
        // Barycentric coordinates of (px, py) in the face's xy projection.
        const double w0 = ((b.x() - px) * (c.y() - py) - (b.y() - py) * (c.x() - px)) / nz;
        const double w1 = ((c.x() - px) * (a.y() - py) - (c.y() - py) * (a.x() - px)) / nz;
        const double w2 = 1.0 - w0 - w1;
        if (w0 < 0.0 || w1 < 0.0 || w2 < 0.0) continue;
        crossings[static_cast<size_t>(y) * n.x() + x].emplace_back(
            w0 * a.z() + w1 * b.z() + w2 * c.z(), nz < 0.0 ? 1 : -1);
      }
    }
  }
  std::vector<char> solid(static_cast<size_t>(n.prod()), 0);
  VoxelPiecesResult out;
  out.cell_size = h;
  for (int y = 0; y < n.y(); ++y) {
    for (int x = 0; x < n.x(); ++x) {
      auto& column = crossings[static_cast<size_t>(y) * n.x() + x];
      std::sort(column.begin(), column.end());
      size_t next = 0;
      int winding = 0;
      for (int z = 0; z < n.z(); ++z) {
        const double cz = origin.z() + h * (z + 0.5);
        while (next < column.size() && column[next].first < cz) winding += column[next++].second;
        solid[index(x, y, z)] = winding > 0 ? 1 : 0;
        out.solid_cells += solid[index(x, y, z)];
      }
    }
  }
  if (out.solid_cells == 0) {
    throw InputError(name +
                     ": no voxel centre lies inside the mesh (is it closed and outward oriented?); "
                     "cannot build its collision pieces");
  }
  // Greedy merge: grow each box along x, then y (whole rows), then z (whole slabs).
  std::vector<char> used(solid.size(), 0);
  auto free_cell = [&](int x, int y, int z) {
    return solid[index(x, y, z)] && !used[index(x, y, z)];
  };
  for (int z = 0; z < n.z(); ++z) {
    for (int y = 0; y < n.y(); ++y) {
      for (int x = 0; x < n.x(); ++x) {
        if (!free_cell(x, y, z)) continue;
        int x1 = x + 1;
        while (x1 < n.x() && free_cell(x1, y, z)) ++x1;
        auto row_free = [&](int yy, int zz) {
          for (int xx = x; xx < x1; ++xx) {
            if (!free_cell(xx, yy, zz)) return false;
          }
          return true;
        };
        int y1 = y + 1;
        while (y1 < n.y() && row_free(y1, z)) ++y1;
        int z1 = z + 1;
        auto slab_free = [&](int zz) {
          for (int yy = y; yy < y1; ++yy) {
            if (!row_free(yy, zz)) return false;
          }
          return true;
        };
        while (z1 < n.z() && slab_free(z1)) ++z1;
        for (int zz = z; zz < z1; ++zz) {
          for (int yy = y; yy < y1; ++yy) {
            for (int xx = x; xx < x1; ++xx) used[index(xx, yy, zz)] = 1;
          }
        }
        out.pieces.push_back(BoxMesh(origin + h * Eigen::Vector3d(x, y, z),
                                     origin + h * Eigen::Vector3d(x1, y1, z1)));
        if (static_cast<int>(out.pieces.size()) > options.max_pieces) {
          throw InputError(name + ": the voxel decomposition needs more than " +
                           std::to_string(options.max_pieces) +
                           " convex pieces; lower cells_along_longest");
        }
      }
    }
  }
  return out;
}

}  // namespace kg
