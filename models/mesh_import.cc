#include "models/mesh_import.h"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <array>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "models/mesh_size_check.h"
#include "runtime/common/error.h"

namespace kg {
namespace {

std::string LowerExtension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext;
}

std::string Metres(double v) {
  std::ostringstream out;
  out.precision(4);
  out << v << " m";
  return out.str();
}

struct Collected {
  std::vector<Eigen::Vector3d> corners;  // 3 per triangle, metres
  std::int64_t dropped = 0;
};

void CollectNode(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, double scale,
                 Collected* out) {
  const aiMatrix4x4 X = parent * node.mTransformation;
  for (unsigned k = 0; k < node.mNumMeshes; ++k) {
    const aiMesh& m = *scene.mMeshes[node.mMeshes[k]];
    for (unsigned f = 0; f < m.mNumFaces; ++f) {
      const aiFace& face = m.mFaces[f];
      if (face.mNumIndices != 3) {
        ++out->dropped;
        continue;
      }
      for (int c = 0; c < 3; ++c) {
        const aiVector3D p = X * m.mVertices[face.mIndices[c]];
        out->corners.emplace_back(scale * p.x, scale * p.y, scale * p.z);
      }
    }
  }
  for (unsigned k = 0; k < node.mNumChildren; ++k)
    CollectNode(scene, *node.mChildren[k], X, scale, out);
}

}  // namespace

MeshUnits ParseMeshUnits(const std::string& text) {
  if (text == "m") return MeshUnits::kMetres;
  if (text == "mm") return MeshUnits::kMillimetres;
  if (text == "cm") return MeshUnits::kCentimetres;
  if (text == "in") return MeshUnits::kInches;
  throw ArgumentError("ParseMeshUnits: units must be 'm', 'mm', 'cm' or 'in', got '" + text + "'");
}

const char* ToString(MeshUnits units) {
  switch (units) {
    case MeshUnits::kMetres:
      return "m";
    case MeshUnits::kMillimetres:
      return "mm";
    case MeshUnits::kCentimetres:
      return "cm";
    case MeshUnits::kInches:
      return "in";
  }
  return "?";
}

double MetresPerUnit(MeshUnits units) {
  switch (units) {
    case MeshUnits::kMetres:
      return 1.0;
    case MeshUnits::kMillimetres:
      return 1e-3;
    case MeshUnits::kCentimetres:
      return 1e-2;
    case MeshUnits::kInches:
      return 0.0254;
  }
  return 1.0;
}

bool MeshImportOptions::IsValid(std::string* error) const {
  if (!(scale >= 0.0) || !std::isfinite(scale)) {
    *error = "scale must be >= 0 (0: from units)";
    return false;
  }
  if (!(min_plausible_size > 0.0 && max_plausible_size > min_plausible_size)) {
    *error = "need 0 < min_plausible_size < max_plausible_size";
    return false;
  }
  return true;
}

ImportedMesh ImportMesh(const std::filesystem::path& path, const MeshImportOptions& options) {
  std::string error;
  KG_CHECK_ARG(options.IsValid(&error), "invalid options: ", error);
  const std::string name = path.string();
  const std::string ext = LowerExtension(path);
  if (ext != ".obj" && ext != ".ply" && ext != ".stl") {
    throw InputError(name + ": unsupported mesh format '" + ext +
                     "' (expected .obj, .ply or .stl)");
  }
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(name + ": mesh file not found");
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(name + ": not a regular file");
  if (!std::ifstream(path, std::ios::binary))
    throw InputError(name + ": cannot open the file for reading");
  if (std::filesystem::file_size(path, ec) == 0) throw InputError(name + ": the file is empty");

  if (ext == ".stl") CheckBinaryStlSize(path);
  if (ext == ".ply") CheckPlyHeader(path);

  Assimp::Importer importer;
  // Positions only, so that JoinIdenticalVertices merges every repeated corner
  // (STL stores a normal per face, which would keep corners apart).
  importer.SetPropertyInteger(
      AI_CONFIG_PP_RVC_FLAGS,
      aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS | aiComponent_COLORS |
          aiComponent_TEXCOORDS | aiComponent_BONEWEIGHTS | aiComponent_ANIMATIONS |
          aiComponent_TEXTURES | aiComponent_LIGHTS | aiComponent_CAMERAS | aiComponent_MATERIALS);
  const aiScene* scene = nullptr;
  std::int64_t corners_read = 0;
  try {
    // Validation before any other step: on a malformed file Assimp's loader
    // can give faces without indices, and its triangulation's asserts then
    // abort the process (found by mesh_fuzzer).
    scene = importer.ReadFile(name, 0);
    if (scene != nullptr && scene->mNumMeshes == 0)
      throw InputError(name + ": the file holds no triangles");
    if (scene != nullptr) scene = importer.ApplyPostProcessing(aiProcess_ValidateDataStructure);
    if (scene != nullptr)
      scene = importer.ApplyPostProcessing(aiProcess_RemoveComponent | aiProcess_Triangulate);
    if (scene != nullptr) {
      for (unsigned k = 0; k < scene->mNumMeshes; ++k)
        corners_read += scene->mMeshes[k]->mNumVertices;
      scene = importer.ApplyPostProcessing(aiProcess_JoinIdenticalVertices);
    }
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(name + ": cannot parse the mesh: " + e.what());
  }
  if (scene == nullptr || scene->mRootNode == nullptr) {
    std::string why = importer.GetErrorString();
    if (why.empty()) why = "unknown assimp error";
    throw InputError(name + ": cannot parse the mesh: " + why);
  }
  if (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)
    throw InputError(name + ": the file is incomplete");

  const double scale = options.scale > 0.0 ? options.scale : MetresPerUnit(options.units);
  Collected c;
  CollectNode(*scene, *scene->mRootNode, aiMatrix4x4(), scale, &c);
  if (c.corners.empty()) {
    throw InputError(
        name + ": the file holds no triangles" +
        (c.dropped ? " (only " + std::to_string(c.dropped) + " points or lines)" : std::string()));
  }

  // Merge identical positions across the file's meshes (bit-exact).
  ImportedMesh out;
  std::map<std::array<double, 3>, int> index_of;
  std::vector<Eigen::Vector3d> unique;
  const Eigen::Index n_faces = static_cast<Eigen::Index>(c.corners.size() / 3);
  out.mesh.faces.resize(3, n_faces);
  for (size_t k = 0; k < c.corners.size(); ++k) {
    const Eigen::Vector3d& p = c.corners[k];
    if (!p.allFinite()) {
      throw InputError(name + ": vertex of face " + std::to_string(k / 3) + " is not finite");
    }
    const auto [it, inserted] = index_of.emplace(std::array<double, 3>{p.x(), p.y(), p.z()},
                                                 static_cast<int>(unique.size()));
    if (inserted) unique.push_back(p);
    out.mesh.faces(static_cast<Eigen::Index>(k % 3), static_cast<Eigen::Index>(k / 3)) = it->second;
  }
  out.mesh.vertices.resize(3, static_cast<Eigen::Index>(unique.size()));
  for (size_t k = 0; k < unique.size(); ++k)
    out.mesh.vertices.col(static_cast<Eigen::Index>(k)) = unique[k];

  MeshImportReport& r = out.report;
  r.file = name;
  r.format = ext.substr(1);
  r.units = options.units;
  r.metres_per_unit = scale;
  r.topology = AnalyzeTopology(out.mesh);
  r.source_meshes = scene->mNumMeshes;
  r.dropped_primitives = c.dropped;
  r.corners_read = corners_read;
  r.bounding_box = BoundingBox(out.mesh);
  r.bounding_diagonal = BoundingDiagonal(out.mesh);
  r.signed_volume = SignedVolume(out.mesh);
  r.surface_area = SurfaceArea(out.mesh);

  if (options.check_size && r.bounding_diagonal > options.max_plausible_size) {
    r.warnings.push_back("bounding diagonal " + Metres(r.bounding_diagonal) + " is above " +
                         Metres(options.max_plausible_size) +
                         (options.units == MeshUnits::kMetres
                              ? ": the file looks like it is in millimetres (--units mm)"
                              : ": check the units"));
  } else if (options.check_size && r.bounding_diagonal < options.min_plausible_size) {
    r.warnings.push_back("bounding diagonal " + Metres(r.bounding_diagonal) + " is below " +
                         Metres(options.min_plausible_size) +
                         (options.units == MeshUnits::kMillimetres
                              ? ": the file looks like it is in metres (--units m)"
                              : ": check the units"));
  }
  if (!r.topology.watertight()) {
    r.warnings.push_back("not watertight: " + std::to_string(r.topology.boundary_edges) +
                         " boundary, " + std::to_string(r.topology.non_manifold_edges) +
                         " non-manifold and " + std::to_string(r.topology.misoriented_edges) +
                         " misoriented edges");
  }
  if (r.topology.degenerate_faces > 0) {
    r.warnings.push_back(std::to_string(r.topology.degenerate_faces) + " degenerate faces");
  }
  if (r.dropped_primitives > 0) {
    r.warnings.push_back(std::to_string(r.dropped_primitives) + " points or lines skipped");
  }
  return out;
}

}  // namespace kg
