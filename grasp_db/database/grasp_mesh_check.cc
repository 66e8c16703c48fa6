#include "grasp_db/database/grasp_mesh_check.h"

#include "runtime/common/error.h"

namespace kg {

void CheckGraspMesh(const TriangleMesh& mesh, const std::string& name) {
  auto fail = [&](const std::string& what) { throw InputError(name + ": " + what); };
  if (mesh.empty()) fail("mesh has no triangles");
  for (Eigen::Index i = 0; i < mesh.num_vertices(); ++i) {
    if (!mesh.vertices.col(i).allFinite()) fail("vertex " + std::to_string(i) + " is not finite");
  }
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f) {
    for (int k = 0; k < 3; ++k) {
      if (mesh.faces(k, f) < 0 || mesh.faces(k, f) >= mesh.num_vertices()) {
        fail("face " + std::to_string(f) + " refers to vertex " + std::to_string(mesh.faces(k, f)) +
             " of " + std::to_string(mesh.num_vertices()));
      }
    }
  }
  if (!(SurfaceArea(mesh) > 0.0)) fail("mesh has zero surface area");
  const MeshTopology t = AnalyzeTopology(mesh);
  if (t.boundary_edges > 0) {
    fail("mesh is not closed: " + std::to_string(t.boundary_edges) +
         " boundary edges (holes); grasp checks need a closed surface");
  }
  if (t.misoriented_edges > 0) {
    fail("faces are inconsistently oriented across " + std::to_string(t.misoriented_edges) +
         " edges");
  }
  if (!(SignedVolume(mesh) > 0.0)) fail("mesh has non-positive volume (faces point inwards?)");
}

}  // namespace kg
