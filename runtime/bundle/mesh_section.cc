#include "runtime/bundle/mesh_section.h"

#include "runtime/common/error.h"

namespace kg {

void WriteMesh(h5::Group& group, const std::string& prefix, const TriangleMesh& mesh) {
  group.WriteMatrix<double>(prefix + "vertices", mesh.vertices.transpose());
  group.WriteMatrix<std::int32_t>(prefix + "faces", mesh.faces.transpose());
}

TriangleMesh ReadMesh(const h5::Group& group, const std::string& prefix) {
  TriangleMesh mesh;
  mesh.vertices = group.ReadMatrix<double>(prefix + "vertices", -1, 3).transpose();
  mesh.faces = group.ReadMatrix<std::int32_t>(prefix + "faces", -1, 3).transpose();
  if (mesh.faces.size() > 0 &&
      (mesh.faces.minCoeff() < 0 || mesh.faces.maxCoeff() >= mesh.num_vertices())) {
    throw InputError(group.Where(prefix + "faces") + ": vertex index out of range [0, " +
                     std::to_string(mesh.num_vertices()) + ")");
  }
  return mesh;
}

void WriteCollisionGeometry(h5::Group& section, const CollisionGeometry& geometry) {
  WriteMesh(section, "mesh_", geometry.mesh);
  std::vector<std::int64_t> voff{0}, foff{0};
  for (const auto& p : geometry.convex_pieces) {
    voff.push_back(voff.back() + p.num_vertices());
    foff.push_back(foff.back() + p.num_faces());
  }
  Eigen::MatrixXd v(voff.back(), 3);
  Eigen::Matrix<std::int32_t, Eigen::Dynamic, Eigen::Dynamic> f(foff.back(), 3);
  for (size_t i = 0; i < geometry.convex_pieces.size(); ++i) {
    const auto& p = geometry.convex_pieces[i];
    v.middleRows(voff[i], p.num_vertices()) = p.vertices.transpose();
    f.middleRows(foff[i], p.num_faces()) = p.faces.transpose();
  }
  section.WriteMatrix<double>("pieces_vertices", v);
  section.WriteMatrix<std::int32_t>("pieces_faces", f);
  section.WriteVector<std::int64_t>("pieces_vertex_offsets", voff);
  section.WriteVector<std::int64_t>("pieces_face_offsets", foff);
}

CollisionGeometry ReadCollisionGeometry(const h5::Group& section) {
  CollisionGeometry g;
  g.mesh = ReadMesh(section, "mesh_");
  const Eigen::MatrixXd v = section.ReadMatrix<double>("pieces_vertices", -1, 3);
  const auto f = section.ReadMatrix<std::int32_t>("pieces_faces", -1, 3);
  const auto voff = section.ReadVector<std::int64_t>("pieces_vertex_offsets");
  const auto foff = section.ReadVector<std::int64_t>("pieces_face_offsets",
                                                     static_cast<std::int64_t>(voff.size()));
  if (voff.empty() || voff.front() != 0 || foff.front() != 0 || voff.back() != v.rows() ||
      foff.back() != f.rows()) {
    throw InputError(section.Where("pieces_vertex_offsets") +
                     ": offsets do not match the piece arrays");
  }
  for (size_t i = 0; i + 1 < voff.size(); ++i) {
    if (voff[i + 1] < voff[i] || foff[i + 1] < foff[i]) {
      throw InputError(section.Where("pieces_vertex_offsets") + ": offsets decrease at piece " +
                       std::to_string(i));
    }
    TriangleMesh p;
    p.vertices = v.middleRows(voff[i], voff[i + 1] - voff[i]).transpose();
    p.faces = f.middleRows(foff[i], foff[i + 1] - foff[i]).transpose();
    if (p.faces.size() > 0 && (p.faces.minCoeff() < 0 || p.faces.maxCoeff() >= p.num_vertices())) {
      throw InputError(section.Where("pieces_faces") + ": piece " + std::to_string(i) +
                       " indexes a vertex out of range");
    }
    g.convex_pieces.push_back(std::move(p));
  }
  return g;
}

}  // namespace kg
