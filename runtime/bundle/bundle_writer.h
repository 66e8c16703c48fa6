#pragma once
// Writes a model bundle atomically: everything goes to a temporary file next
// to the target, which is renamed over the target only by Commit(). If the
// writer is destroyed without Commit() (an exception while building), the
// temporary file is removed and the target is left untouched.

#include <filesystem>
#include <optional>

#include "runtime/bundle/bundle_meta.h"
#include "runtime/bundle/h5.h"

namespace kg {

class BundleWriter {
 public:
  // Creates "<path>.tmp.<pid>" and writes /meta. Throws kg::InputError when
  // the folder does not exist or is not writable, kg::ArgumentError when
  // meta.name is empty.
  BundleWriter(std::filesystem::path path, BundleMeta meta);
  BundleWriter(const BundleWriter&) = delete;
  BundleWriter& operator=(const BundleWriter&) = delete;
  ~BundleWriter();

  // Creates the section group `name` (kPpfSection, kGraspSection, ...:
  // bundle_sections.h), for the section's WriteXxx.
  h5::Group CreateSection(const std::string& name);
  const BundleMeta& meta() const { return meta_; }

  // Flushes, closes and renames onto the target path.
  void Commit();

 private:
  std::filesystem::path path_;
  std::filesystem::path tmp_path_;
  BundleMeta meta_;
  std::optional<h5::File> file_;
  bool committed_ = false;
};

}  // namespace kg
