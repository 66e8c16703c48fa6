#pragma once
// Opens a model bundle read-only and validates /meta (schema version, required
// attributes). Section readers (bundle_sections.h lists them: PPF model, grasp
// set, CDS model, collision geometry) take the h5::Group this hands out and
// validate their own datasets.

#include <filesystem>
#include <string>
#include <vector>

#include "runtime/bundle/bundle_meta.h"
#include "runtime/bundle/h5.h"

namespace kg {

class BundleReader {
 public:
  // Checks the seal (bundle_seal.h) before HDF5 reads a byte. Throws
  // kg::InputError naming the file for: a missing, unsealed, truncated or
  // corrupt file; a missing /meta or attribute; an unknown schema version;
  // units other than "m"; an unknown symmetry.
  explicit BundleReader(const std::filesystem::path& path);

  const BundleMeta& meta() const { return meta_; }
  const std::filesystem::path& path() const { return path_; }
  bool HasSection(const std::string& name) const;
  // Throws kg::InputError when the section is absent.
  h5::Group Section(const std::string& name) const;
  // Names of the sections present, sorted.
  std::vector<std::string> Sections() const;
  h5::Group Root() const { return file_.Root(); }

 private:
  std::filesystem::path path_;
  h5::File file_;
  BundleMeta meta_;
};

}  // namespace kg
