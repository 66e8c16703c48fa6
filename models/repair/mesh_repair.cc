#include "models/repair/mesh_repair.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/alpha_wrap_3.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <sstream>
#include <unordered_map>

#include "runtime/common/error.h"

namespace kg {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Polygon = std::vector<std::size_t>;

struct Soup {
  std::vector<Point> points;
  std::vector<Polygon> polygons;
};

// The vertices on an edge that only one face uses (a seam or a hole).
std::vector<bool> BoundaryVertices(const TriangleMesh& mesh) {
  std::unordered_map<std::uint64_t, int> uses;
  auto key = [](int a, int b) {
    return (static_cast<std::uint64_t>(std::min(a, b)) << 32) |
           static_cast<std::uint32_t>(std::max(a, b));
  };
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) ++uses[key(mesh.faces(k, f), mesh.faces((k + 1) % 3, f))];
  std::vector<bool> boundary(static_cast<size_t>(mesh.num_vertices()), false);
  for (const auto& [edge, n] : uses) {
    if (n != 1) continue;
    boundary[static_cast<size_t>(edge >> 32)] = true;
    boundary[static_cast<size_t>(edge & 0xFFFFFFFFu)] = true;
  }
  return boundary;
}

// Boundary vertices closer than `tol` share one representative (the first
// met, in a grid of `tol` cells: a vertex looks in its cell and the 26
// around it); the weld closes seams and never touches a closed part of the
// surface. Returns the welded soup; `merged` counts the vertices folded into another.
Soup Weld(const TriangleMesh& mesh, double tol, std::int64_t* merged) {
  Soup soup;
  const std::vector<bool> boundary = BoundaryVertices(mesh);
  std::vector<std::size_t> index_of(static_cast<size_t>(mesh.num_vertices()));
  std::unordered_map<std::int64_t, std::vector<std::size_t>> cells;
  auto key = [](std::int64_t x, std::int64_t y, std::int64_t z) {
    return (x * 73856093) ^ (y * 19349663) ^ (z * 83492791);
  };
  *merged = 0;
  for (Eigen::Index v = 0; v < mesh.num_vertices(); ++v) {
    const Eigen::Vector3d p = mesh.vertices.col(v);
    if (!boundary[static_cast<size_t>(v)]) {
      index_of[static_cast<size_t>(v)] = soup.points.size();
      soup.points.emplace_back(p.x(), p.y(), p.z());
      continue;
    }
    const Eigen::Vector3d c = (p / tol).array().floor();
    const auto cx = static_cast<std::int64_t>(c.x()), cy = static_cast<std::int64_t>(c.y()),
               cz = static_cast<std::int64_t>(c.z());
    std::size_t found = soup.points.size();
    for (int dx = -1; dx <= 1 && found == soup.points.size(); ++dx) {
      for (int dy = -1; dy <= 1 && found == soup.points.size(); ++dy) {
        for (int dz = -1; dz <= 1 && found == soup.points.size(); ++dz) {
          const auto it = cells.find(key(cx + dx, cy + dy, cz + dz));
          if (it == cells.end()) continue;
          for (std::size_t r : it->second) {
            const Point& q = soup.points[r];
            const double d2 = (q.x() - p.x()) * (q.x() - p.x()) +
                              (q.y() - p.y()) * (q.y() - p.y()) + (q.z() - p.z()) * (q.z() - p.z());
            if (d2 <= tol * tol) {
              found = r;
              break;
            }
          }
        }
      }
    }
    if (found == soup.points.size()) {
      soup.points.emplace_back(p.x(), p.y(), p.z());
      cells[key(cx, cy, cz)].push_back(found);
    } else {
      ++*merged;
    }
    index_of[static_cast<size_t>(v)] = found;
  }
  soup.polygons.reserve(static_cast<size_t>(mesh.num_faces()));
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f) {
    soup.polygons.push_back({index_of[static_cast<size_t>(mesh.faces(0, f))],
                             index_of[static_cast<size_t>(mesh.faces(1, f))],
                             index_of[static_cast<size_t>(mesh.faces(2, f))]});
  }
  return soup;
}

TriangleMesh ToTriangleMesh(const Mesh& m) {
  TriangleMesh out;
  std::vector<int> index(m.number_of_vertices() + m.number_of_removed_vertices(), -1);
  out.vertices.resize(3, static_cast<Eigen::Index>(m.number_of_vertices()));
  int n = 0;
  for (Mesh::Vertex_index v : m.vertices()) {
    const Point& p = m.point(v);
    out.vertices.col(n) = Eigen::Vector3d(p.x(), p.y(), p.z());
    index[v.idx()] = n++;
  }
  out.faces.resize(3, static_cast<Eigen::Index>(m.number_of_faces()));
  Eigen::Index f = 0;
  for (Mesh::Face_index face : m.faces()) {
    int k = 0;
    for (Mesh::Vertex_index v : CGAL::vertices_around_face(m.halfedge(face), m)) {
      if (k < 3) out.faces(k, f) = index[v.idx()];
      ++k;
    }
    KG_CHECK_ARG(k == 3, "internal: a repaired face has ", k, " corners");
    ++f;
  }
  return out;
}

// Bounding diagonal of a boundary cycle, metres.
double CycleSize(const Mesh& m, Mesh::Halfedge_index h) {
  Eigen::AlignedBox3d box;
  for (Mesh::Halfedge_index e : CGAL::halfedges_around_face(h, m)) {
    const Point& p = m.point(m.target(e));
    box.extend(Eigen::Vector3d(p.x(), p.y(), p.z()));
  }
  return box.diagonal().norm();
}

std::int64_t CycleLength(const Mesh& m, Mesh::Halfedge_index h) {
  std::int64_t n = 0;
  for (Mesh::Halfedge_index e : CGAL::halfedges_around_face(h, m)) {
    (void)e;
    ++n;
  }
  return n;
}

TriangleMesh Wrap(const TriangleMesh& input, const std::string& label, double alpha,
                  double offset) {
  std::vector<Point> points;
  points.reserve(static_cast<size_t>(input.num_vertices()));
  for (Eigen::Index v = 0; v < input.num_vertices(); ++v)
    points.emplace_back(input.vertices(0, v), input.vertices(1, v), input.vertices(2, v));
  std::vector<std::array<std::size_t, 3>> faces;
  for (Eigen::Index f = 0; f < input.num_faces(); ++f) {
    const std::array<std::size_t, 3> t = {static_cast<size_t>(input.faces(0, f)),
                                          static_cast<size_t>(input.faces(1, f)),
                                          static_cast<size_t>(input.faces(2, f))};
    if (t[0] != t[1] && t[1] != t[2] && t[0] != t[2]) faces.push_back(t);
  }
  // CGAL's wrap crashes on an empty soup (found by mesh_fuzzer).
  if (faces.empty())
    throw InputError(label + ": no face has three distinct corners; there is no surface to wrap");
  Mesh wrap;
  CGAL::alpha_wrap_3(points, faces, alpha, offset, wrap);
  return ToTriangleMesh(wrap);
}

}  // namespace

bool MeshRepairOptions::IsValid(std::string* error) const {
  auto fail = [&](const char* why) {
    if (error) *error = why;
    return false;
  };
  if (!(weld_tolerance_rel >= 0.0 && weld_tolerance_rel < 0.01))
    return fail("weld_tolerance_rel must be in [0, 0.01)");
  if (max_hole_edges < 3) return fail("max_hole_edges must be >= 3");
  if (!(max_hole_size_rel > 0.0)) return fail("max_hole_size_rel must be > 0");
  if (!(wrap_alpha_rel > 0.0 && wrap_alpha_rel < 1.0))
    return fail("wrap_alpha_rel must be in (0, 1)");
  if (!(wrap_offset_rel > 0.0 && wrap_offset_rel < wrap_alpha_rel))
    return fail("wrap_offset_rel must be in (0, wrap_alpha_rel)");
  if (force_wrap && !allow_wrap) return fail("force_wrap needs allow_wrap");
  return true;
}

bool MeshRepairReport::untouched() const {
  return vertices_welded == 0 && degenerate_faces_removed == 0 && duplicate_faces_removed == 0 &&
         faces_reoriented == 0 && non_manifold_splits == 0 && holes_filled == 0 &&
         small_components_removed == 0 && !flipped_outward && !wrapped;
}

std::string MeshRepairReport::BriefReport() const {
  if (untouched()) return "nothing: the mesh is closed";
  std::ostringstream s;
  s.precision(3);
  std::vector<std::string> parts;
  auto add = [&](std::int64_t n, const std::string& what) {
    if (n > 0) parts.push_back(std::to_string(n) + " " + what);
  };
  add(vertices_welded, "vertices welded");
  add(degenerate_faces_removed, "degenerate faces removed");
  add(duplicate_faces_removed, "duplicate faces removed");
  add(faces_reoriented, "faces reoriented");
  add(non_manifold_splits, "non-manifold vertices split");
  add(holes_filled, "holes filled (" + std::to_string(hole_faces_added) + " faces)");
  add(small_components_removed, "small components removed");
  if (flipped_outward) parts.push_back("turned outward");
  for (size_t k = 0; k < parts.size(); ++k) s << (k ? ", " : "") << parts[k];
  if (wrapped) {
    s << (parts.empty() ? "" : "; ") << "still open (" << holes_left << " holes too large to fill, "
      << before.boundary_edges << " boundary edges in the input): "
      << "replaced by its alpha wrap (alpha " << 1e3 * wrap_alpha << " mm, offset "
      << 1e3 * wrap_offset << " mm)";
  }
  return s.str();
}

RepairedMesh RepairMesh(const TriangleMesh& mesh, const std::string& label,
                        const MeshRepairOptions& options) {
  std::string why;
  KG_CHECK_ARG(options.IsValid(&why), "invalid options: ", why);
  KG_CHECK_ARG(!mesh.empty(), "the mesh has no faces");
  const auto t0 = std::chrono::steady_clock::now();
  RepairedMesh out;
  MeshRepairReport& r = out.report;
  r.before = AnalyzeTopology(mesh);
  const double diagonal = BoundingDiagonal(mesh);
  KG_CHECK_ARG(diagonal > 0.0, "the mesh has zero extent");
  r.weld_tolerance = options.weld_tolerance_rel * diagonal;

  // 1-2. Weld, then drop what the weld made degenerate and duplicate faces.
  Soup soup = Weld(mesh, std::max(r.weld_tolerance, 1e-12), &r.vertices_welded);
  const std::size_t faces_welded = soup.polygons.size();
  std::vector<Polygon> kept;
  kept.reserve(soup.polygons.size());
  for (Polygon& p : soup.polygons) {
    if (p[0] != p[1] && p[1] != p[2] && p[0] != p[2]) kept.push_back(std::move(p));
  }
  r.degenerate_faces_removed = static_cast<std::int64_t>(faces_welded - kept.size());
  soup.polygons = std::move(kept);
  const std::size_t before_dedup = soup.polygons.size();
  PMP::merge_duplicate_polygons_in_polygon_soup(soup.points, soup.polygons);
  r.duplicate_faces_removed = static_cast<std::int64_t>(before_dedup - soup.polygons.size());
  PMP::remove_isolated_points_in_polygon_soup(soup.points, soup.polygons);

  // 3. Consistent orientation; non-manifold edges split into manifold sheets.
  const std::vector<Polygon> unoriented = soup.polygons;
  const std::size_t points_before = soup.points.size();
  PMP::orient_polygon_soup(soup.points, soup.polygons);
  r.non_manifold_splits = static_cast<std::int64_t>(soup.points.size() - points_before);
  for (size_t k = 0; k < soup.polygons.size(); ++k) {
    // Reversed when the cyclic order of the first two (original) corners changed.
    const Polygon& a = unoriented[k];
    const Polygon& b = soup.polygons[k];
    const auto pos = std::find(b.begin(), b.end(), a[0]);
    if (pos == b.end()) continue;  // a split renamed this corner; orientation not comparable
    const std::size_t i = static_cast<std::size_t>(pos - b.begin());
    if (b[(i + 1) % 3] != a[1]) ++r.faces_reoriented;
  }
  Mesh m;
  PMP::polygon_soup_to_polygon_mesh(soup.points, soup.polygons, m);
  r.non_manifold_splits += static_cast<std::int64_t>(PMP::duplicate_non_manifold_vertices(m));

  // 4. Zero-area faces (three distinct but collinear corners).
  const std::size_t faces_before = m.number_of_faces();
  PMP::remove_degenerate_faces(m);
  m.collect_garbage();
  r.degenerate_faces_removed += static_cast<std::int64_t>(
      faces_before - std::min<std::size_t>(faces_before, m.number_of_faces()));

  // 5. Small holes.
  std::vector<Mesh::Halfedge_index> cycles;
  PMP::extract_boundary_cycles(m, std::back_inserter(cycles));
  for (Mesh::Halfedge_index h : cycles) {
    if (CycleLength(m, h) > options.max_hole_edges ||
        CycleSize(m, h) > options.max_hole_size_rel * diagonal) {
      ++r.holes_left;
      continue;
    }
    std::vector<Mesh::Face_index> patch;
    std::vector<Mesh::Vertex_index> added;
    PMP::triangulate_and_refine_hole(m, h, std::back_inserter(patch), std::back_inserter(added));
    if (patch.empty()) {
      ++r.holes_left;
    } else {
      ++r.holes_filled;
      r.hole_faces_added += static_cast<std::int64_t>(patch.size());
    }
  }

  // Slivers the steps above cut off (two back-to-back faces, a lone fan).
  const std::size_t min_faces = std::max<std::size_t>(4, m.number_of_faces() / 100);
  r.small_components_removed =
      static_cast<std::int64_t>(PMP::keep_large_connected_components(m, min_faces));
  m.collect_garbage();

  // 6. Outward, when closed. Nothing may be left (a file of slivers): an
  // empty mesh has no border, but is not a closed surface (and CGAL's
  // orientation crashes on it; found by mesh_fuzzer).
  TriangleMesh closed;
  bool is_closed = m.number_of_faces() > 0 && CGAL::is_closed(m) && !options.force_wrap;
  if (is_closed) {
    const bool was_outward = PMP::is_outward_oriented(m);
    PMP::orient_to_bound_a_volume(m);
    r.flipped_outward = !was_outward;
    closed = ToTriangleMesh(m);
    is_closed = AnalyzeTopology(closed).watertight() && SignedVolume(closed) > 0.0;
  }
  if (is_closed) {
    out.mesh = std::move(closed);
  } else {
    if (!options.allow_wrap) {
      std::ostringstream msg;
      msg << label << ": the mesh is not closed after repair (" << r.holes_left
          << " holes too large to fill; " << r.before.boundary_edges << " boundary and "
          << r.before.non_manifold_edges
          << " non-manifold edges in the file); without --no-wrap it is replaced by its "
             "watertight wrap, or close it in a modeller";
      throw InputError(msg.str());
    }
    r.wrapped = true;
    r.wrap_alpha = options.wrap_alpha_rel * diagonal;
    r.wrap_offset = options.wrap_offset_rel * diagonal;
    out.mesh = Wrap(mesh, label, r.wrap_alpha, r.wrap_offset);
  }
  r.after = AnalyzeTopology(out.mesh);
  if (!r.after.watertight() || !(SignedVolume(out.mesh) > 0.0)) {
    std::ostringstream msg;
    msg << label << ": the repaired mesh is still not closed (" << r.after.boundary_edges
        << " boundary, " << r.after.non_manifold_edges << " non-manifold, "
        << r.after.misoriented_edges << " misoriented edges); close it in a modeller";
    throw InputError(msg.str());
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace kg
