#pragma once
// Triangle meshes and the measurements kgrasp needs of them.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <random>
#include <vector>

#include "runtime/geometry/pose.h"
#include "runtime/geometry/surflet.h"

namespace kg {

// An indexed triangle mesh. Faces are counter-clockwise seen from outside, so
// (v1 - v0) x (v2 - v0) points outward on a closed, well-oriented mesh.
struct TriangleMesh {
  Eigen::Matrix3Xd vertices;  // (3 x V), metres, in the owner's frame
  Eigen::Matrix3Xi faces;     // (3 x F), vertex indices

  Eigen::Index num_vertices() const { return vertices.cols(); }
  Eigen::Index num_faces() const { return faces.cols(); }
  bool empty() const { return faces.cols() == 0; }

  // Corner k (0..2) of face f.
  Eigen::Vector3d corner(Eigen::Index f, int k) const { return vertices.col(faces(k, f)); }
  // Unnormalised face normal (length = twice the area).
  Eigen::Vector3d face_cross(Eigen::Index f) const;
};

// What an import or a generator reports about a mesh's topology.
struct MeshTopology {
  std::int64_t triangles = 0;
  std::int64_t vertices = 0;
  std::int64_t boundary_edges = 0;      // edges with one face: holes
  std::int64_t non_manifold_edges = 0;  // edges with more than two faces
  std::int64_t misoriented_edges = 0;   // two faces traversing the edge the same way
  std::int64_t degenerate_faces = 0;    // zero area or repeated vertex
  std::int64_t unused_vertices = 0;
  std::int64_t components = 0;  // face-connected components
  // Closed: no boundary and no non-manifold edges, consistently oriented.
  bool watertight() const {
    return boundary_edges == 0 && non_manifold_edges == 0 && misoriented_edges == 0;
  }
  bool manifold() const { return non_manifold_edges == 0; }
};

// Edge and face statistics of `mesh`. A face is degenerate when its area is
// below `area_eps` (square metres) or two of its indices coincide.
MeshTopology AnalyzeTopology(const TriangleMesh& mesh, double area_eps = 1e-14);

// Signed volume by the divergence theorem, cubic metres (positive for an
// outward-oriented closed mesh).
double SignedVolume(const TriangleMesh& mesh);
double SurfaceArea(const TriangleMesh& mesh);
Eigen::AlignedBox3d BoundingBox(const TriangleMesh& mesh);
// Largest distance between two vertices' bounding-box corners: the diagonal
// of the axis-aligned box, metres. Cheap upper bound of the diameter.
double BoundingDiagonal(const TriangleMesh& mesh);

// The mesh with every vertex mapped through X_AB (mesh given in B, result in A).
TriangleMesh Transformed(const TriangleMesh& mesh_B, const Pose& X_AB);
// Concatenates meshes (vertex indices offset), no welding.
TriangleMesh Merge(const std::vector<TriangleMesh>& meshes);
// The mesh scaled uniformly about the origin.
TriangleMesh Scaled(const TriangleMesh& mesh, double factor);

// Generalised winding number of `p` (1 inside a closed outward mesh, 0
// outside, robust to small holes). O(F) per query.
double WindingNumber(const TriangleMesh& mesh, const Eigen::Vector3d& p);
inline bool IsInside(const TriangleMesh& mesh, const Eigen::Vector3d& p) {
  return WindingNumber(mesh, p) > 0.5;
}

// `n` surflets sampled uniformly by area, normals from the faces. Throws
// kg::ArgumentError on an empty mesh or a mesh of zero area.
Surflets SampleSurface(const TriangleMesh& mesh, Eigen::Index n, std::mt19937& rng);

}  // namespace kg
