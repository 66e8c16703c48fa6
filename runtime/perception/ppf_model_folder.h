#pragma once
// The PPF models of a folder of bundles: every *.h5 file in it, in file-name
// order, that has a "ppf" section.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "runtime/ppf/ppf_model.h"

namespace kg {

struct PpfModelFolder {
  std::vector<std::shared_ptr<const PpfModel>> models;  // in file-name order
  std::vector<std::filesystem::path> skipped;           // bundles without a ppf section
  std::vector<std::string> detection_only;  // models whose bundle has no grasps (from a cloud)
};

// Reads the bundles one after the other (HDF5 is not thread-safe in this
// build) and indexes each model (the PpfModel constructor: checks, hash
// table, k-d tree) on a thread of its own while the next file is read.
// Throws kg::InputError naming the folder when it is not one or holds no
// bundle with a ppf section, and naming the file for a bad bundle or one
// whose ppf model is of another object than the bundle (the first such file
// in name order).
PpfModelFolder LoadPpfModelFolder(const std::filesystem::path& folder);

}  // namespace kg
