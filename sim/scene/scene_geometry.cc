#include "sim/scene/scene_geometry.h"

#include <map>

#include "runtime/bundle/bundle_reader.h"
#include "runtime/bundle/bundle_sections.h"
#include "runtime/bundle/mesh_section.h"
#include "runtime/common/error.h"

namespace kg {

ObjectGeometry LoadObjectGeometry(const std::filesystem::path& bundle_dir,
                                  const std::string& name) {
  const std::filesystem::path path = bundle_dir / (name + ".h5");
  if (!std::filesystem::is_regular_file(path)) {
    throw InputError(path.string() + ": no bundle for object '" + name + "' (build it first)");
  }
  const BundleReader reader(path);
  if (reader.meta().name != name) {
    throw InputError(path.string() + ": holds object '" + reader.meta().name + "', expected '" +
                     name + "'");
  }
  ObjectGeometry out;
  out.geometry = ReadCollisionGeometry(reader.Section(kCollisionSection));
  out.symmetry = reader.meta().symmetry;
  if (out.geometry.mesh.empty()) {
    throw InputError(path.string() + ":/" + kCollisionSection + ": the object mesh is empty");
  }
  return out;
}

void LoadSceneGeometry(Scene& scene, const std::filesystem::path& bundle_dir) {
  std::map<std::string, ObjectGeometry> loaded;
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    SceneObject& o = scene.objects[i];
    auto it = loaded.find(o.name);
    if (it == loaded.end()) {
      try {
        it = loaded.emplace(o.name, LoadObjectGeometry(bundle_dir, o.name)).first;
      } catch (const InputError& e) {
        throw InputError("scene object " + std::to_string(i) + " ('" + o.name + "'): " + e.what());
      }
    }
    o.geometry = it->second.geometry;
    o.symmetry = it->second.symmetry;
  }
}

}  // namespace kg
