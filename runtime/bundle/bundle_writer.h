#pragma once
// Writes a model bundle atomically: the HDF5 file is built in memory (so
// HDF5 never meets a full disk or a file-size limit), and Commit() seals its
// image (bundle_seal.h) and writes it to a temporary next to the target,
// renamed over the target (runtime/common/atomic_file.h). If the writer is
// destroyed without Commit() (an exception while building), nothing is
// written and the target is left untouched.

#include <filesystem>
#include <optional>

#include "runtime/bundle/bundle_meta.h"
#include "runtime/bundle/h5.h"

namespace kg {

class BundleWriter {
 public:
  // Starts the in-memory file and writes /meta. Throws kg::InputError when
  // the folder does not exist, kg::ArgumentError when meta.name is empty.
  BundleWriter(std::filesystem::path path, BundleMeta meta);
  BundleWriter(const BundleWriter&) = delete;
  BundleWriter& operator=(const BundleWriter&) = delete;
  ~BundleWriter();

  // Creates the section group `name` (kPpfSection, kGraspSection, ...:
  // bundle_sections.h), for the section's WriteXxx.
  h5::Group CreateSection(const std::string& name);
  const BundleMeta& meta() const { return meta_; }

  // Seals the file and writes it onto the target path. Throws kg::InputError
  // naming the target when it cannot be written (the target is then as it was).
  void Commit();

 private:
  std::filesystem::path path_;
  BundleMeta meta_;
  std::optional<h5::File> file_;
  bool committed_ = false;
};

}  // namespace kg
