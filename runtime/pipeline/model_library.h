#pragma once
// The models the runtime grasps with: one ObjectModel per bundle, loaded
// from a folder. The runtime loads bundles and nothing else, and refuses a
// folder with a bad bundle rather than running without it.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "runtime/pipeline/object_model.h"

namespace kg {

class ModelLibrary {
 public:
  ModelLibrary() = default;
  // Throws kg::ArgumentError for a model without a PPF model, grasp set or
  // reach dynamics, or two models of one name.
  explicit ModelLibrary(std::vector<ObjectModel> models);

  // Loads <folder>/<name>.h5 for every name in `names`, or every *.h5 in the
  // folder (sorted by file name) when `names` is empty. Throws
  // kg::InputError naming the file for a missing folder, a folder without
  // bundles, a missing or bad bundle (LoadObjectModel), or a bundle whose
  // object name is not its file stem; kg::ArgumentError for a name given twice.
  static ModelLibrary LoadFolder(const std::filesystem::path& folder,
                                 const std::vector<std::string>& names = {});

  const std::vector<ObjectModel>& models() const { return models_; }
  size_t size() const { return models_.size(); }
  bool empty() const { return models_.empty(); }
  const ObjectModel& operator[](size_t i) const { return models_[i]; }
  // Index of the model named `name`, or -1.
  int Find(const std::string& name) const;
  // The PPF models in library order (a Detector's model index is a library index).
  std::vector<std::shared_ptr<const PpfModel>> PpfModels() const;
  std::vector<std::string> Names() const;

 private:
  std::vector<ObjectModel> models_;
};

}  // namespace kg
