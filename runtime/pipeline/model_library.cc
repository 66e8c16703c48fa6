#include "runtime/pipeline/model_library.h"

#include <algorithm>
#include <set>

#include "runtime/common/error.h"

namespace kg {

ModelLibrary::ModelLibrary(std::vector<ObjectModel> models) : models_(std::move(models)) {
  std::set<std::string> seen;
  for (const ObjectModel& m : models_) {
    KG_CHECK_ARG(m.ppf != nullptr, "model '", m.name(), "' has no PPF model");
    KG_CHECK_ARG(m.grasps != nullptr, "model '", m.name(), "' has no grasp set");
    KG_CHECK_ARG(m.cds != nullptr, "model '", m.name(), "' has no reach dynamics");
    KG_CHECK_ARG(m.collision != nullptr, "model '", m.name(), "' has no collision geometry");
    KG_CHECK_ARG(seen.insert(m.name()).second, "two models of '", m.name(), "'");
  }
}

ModelLibrary ModelLibrary::LoadFolder(const std::filesystem::path& folder,
                                      const std::vector<std::string>& names) {
  if (!std::filesystem::is_directory(folder))
    throw InputError(folder.string() + ": no such bundle folder");
  std::vector<std::filesystem::path> files;
  if (names.empty()) {
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
      if (entry.is_regular_file() && entry.path().extension() == ".h5")
        files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    if (files.empty()) throw InputError(folder.string() + ": no bundles (*.h5) in the folder");
  } else {
    for (const std::string& name : names) {
      const std::filesystem::path path = folder / (name + ".h5");
      if (!std::filesystem::is_regular_file(path)) {
        throw InputError(path.string() + ": no bundle for object '" + name +
                         "' (build it with `kgrasp bundle build`)");
      }
      files.push_back(path);
    }
  }
  std::vector<ObjectModel> models;
  for (const auto& path : files) {
    ObjectModel m = LoadObjectModel(path);
    if (m.name() != path.stem().string()) {
      throw InputError(path.string() + ": holds object '" + m.name() + "', expected '" +
                       path.stem().string() + "'");
    }
    models.push_back(std::move(m));
  }
  return ModelLibrary(std::move(models));
}

int ModelLibrary::Find(const std::string& name) const {
  for (size_t i = 0; i < models_.size(); ++i) {
    if (models_[i].name() == name) return static_cast<int>(i);
  }
  return -1;
}

std::vector<std::shared_ptr<const PpfModel>> ModelLibrary::PpfModels() const {
  std::vector<std::shared_ptr<const PpfModel>> out;
  for (const ObjectModel& m : models_) out.push_back(m.ppf);
  return out;
}

std::vector<std::string> ModelLibrary::Names() const {
  std::vector<std::string> out;
  for (const ObjectModel& m : models_) out.push_back(m.name());
  return out;
}

}  // namespace kg
