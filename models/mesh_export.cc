#include "models/mesh_export.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <iomanip>

#include "runtime/common/atomic_file.h"
#include "runtime/common/error.h"

namespace kg {
namespace {

std::string LowerExtension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext;
}

template <typename T>
void PutLe(std::ostream& out, T value) {
  // The build targets little-endian machines (x86-64, aarch64).
  out.write(reinterpret_cast<const char*>(&value), sizeof(T));
}

void WriteObjBody(std::ostream& out, const TriangleMesh& mesh, Eigen::Index index_offset) {
  for (Eigen::Index i = 0; i < mesh.num_vertices(); ++i) {
    out << "v " << mesh.vertices(0, i) << ' ' << mesh.vertices(1, i) << ' ' << mesh.vertices(2, i)
        << '\n';
  }
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f) {
    out << "f " << mesh.faces(0, f) + index_offset + 1 << ' ' << mesh.faces(1, f) + index_offset + 1
        << ' ' << mesh.faces(2, f) + index_offset + 1 << '\n';
  }
}

void WritePly(std::ostream& out, const TriangleMesh& mesh, bool binary) {
  out << "ply\nformat " << (binary ? "binary_little_endian" : "ascii") << " 1.0\n"
      << "comment kgrasp mesh, metres\n"
      << "element vertex " << mesh.num_vertices() << "\n"
      << "property double x\nproperty double y\nproperty double z\n"
      << "element face " << mesh.num_faces() << "\n"
      << "property list uchar int vertex_indices\nend_header\n";
  for (Eigen::Index i = 0; i < mesh.num_vertices(); ++i) {
    if (binary) {
      for (int k = 0; k < 3; ++k) PutLe<double>(out, mesh.vertices(k, i));
    } else {
      out << mesh.vertices(0, i) << ' ' << mesh.vertices(1, i) << ' ' << mesh.vertices(2, i)
          << '\n';
    }
  }
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f) {
    if (binary) {
      PutLe<std::uint8_t>(out, 3);
      for (int k = 0; k < 3; ++k) PutLe<std::int32_t>(out, mesh.faces(k, f));
    } else {
      out << "3 " << mesh.faces(0, f) << ' ' << mesh.faces(1, f) << ' ' << mesh.faces(2, f) << '\n';
    }
  }
}

void WriteStl(std::ostream& out, const TriangleMesh& mesh) {
  // The header must not start with "solid" (readers take that for ASCII STL).
  std::string header = "kgrasp binary STL, metres";
  header.resize(80, ' ');
  out.write(header.data(), 80);
  PutLe<std::uint32_t>(out, static_cast<std::uint32_t>(mesh.num_faces()));
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f) {
    const Eigen::Vector3d n = mesh.face_cross(f).normalized();
    for (int k = 0; k < 3; ++k) PutLe<float>(out, static_cast<float>(n.allFinite() ? n(k) : 0.0));
    for (int c = 0; c < 3; ++c) {
      for (int k = 0; k < 3; ++k) PutLe<float>(out, static_cast<float>(mesh.corner(f, c)(k)));
    }
    PutLe<std::uint16_t>(out, 0);
  }
}

}  // namespace

MeshFileFormat MeshFileFormatFor(const std::filesystem::path& path) {
  const std::string ext = LowerExtension(path);
  if (ext == ".obj") return MeshFileFormat::kObj;
  if (ext == ".ply") return MeshFileFormat::kPlyBinary;
  if (ext == ".stl") return MeshFileFormat::kStl;
  throw ArgumentError("MeshFileFormatFor: unsupported extension '" + ext + "' of " + path.string() +
                      " (use .obj, .ply or .stl)");
}

void WriteMeshFile(const std::filesystem::path& path, const TriangleMesh& mesh,
                   MeshFileFormat format) {
  WriteStreamAtomically(path, [&](std::ostream& out) {
    out << std::setprecision(17);
    switch (format) {
      case MeshFileFormat::kObj:
        out << "# kgrasp mesh, metres\n";
        WriteObjBody(out, mesh, 0);
        break;
      case MeshFileFormat::kPlyAscii:
        WritePly(out, mesh, false);
        break;
      case MeshFileFormat::kPlyBinary:
        WritePly(out, mesh, true);
        break;
      case MeshFileFormat::kStl:
        WriteStl(out, mesh);
        break;
    }
  });
}

void WriteObjGroups(const std::filesystem::path& path, const std::vector<TriangleMesh>& meshes,
                    const std::vector<std::string>& names) {
  KG_CHECK_ARG(names.size() == meshes.size(), "need one name per mesh: ", names.size(),
               " names for ", meshes.size(), " meshes");
  WriteStreamAtomically(path, [&](std::ostream& out) {
    out << std::setprecision(17) << "# kgrasp meshes, metres\n";
    Eigen::Index offset = 0;
    for (size_t k = 0; k < meshes.size(); ++k) {
      out << "o " << names[k] << '\n';
      WriteObjBody(out, meshes[k], offset);
      offset += meshes[k].num_vertices();
    }
  });
}

}  // namespace kg
