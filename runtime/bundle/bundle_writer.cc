#include "runtime/bundle/bundle_writer.h"

#include <ctime>

#include "runtime/bundle/bundle_seal.h"
#include "runtime/common/atomic_file.h"
#include "runtime/common/error.h"

namespace kg {

std::string UtcNowIso8601() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

BundleWriter::BundleWriter(std::filesystem::path path, BundleMeta meta)
    : path_(std::move(path)), meta_(std::move(meta)) {
  KG_CHECK_ARG(!meta_.name.empty(), "meta.name must not be empty");
  KG_CHECK_ARG(meta_.units == "m", "bundles are in metres, got units '", meta_.units, "'");
  if (meta_.created_utc.empty()) meta_.created_utc = UtcNowIso8601();
  const auto dir = path_.has_parent_path() ? path_.parent_path() : std::filesystem::path(".");
  if (!std::filesystem::is_directory(dir)) {
    throw InputError(path_.string() + ": output folder '" + dir.string() + "' does not exist");
  }
  file_.emplace(h5::File::CreateInMemory(path_.string(), kBundleSealBytes));
  h5::Group m = file_->Root().CreateGroup("meta");
  m.SetAttr("name", meta_.name);
  m.SetAttr("units", meta_.units);
  m.SetAttr("symmetry", std::string(ToString(meta_.symmetry)));
  m.SetAttr("schema_version", meta_.schema_version);
  m.SetAttr("tool_version", meta_.tool_version);
  m.SetAttr("build_params", meta_.build_params);
  m.SetAttr("seed", meta_.seed);
  m.SetAttr("source_hash", meta_.source_hash);
  m.SetAttr("created_utc", meta_.created_utc);
}

BundleWriter::~BundleWriter() {
  if (committed_ || !file_) return;
  try {
    file_->Close();
  } catch (...) {
  }
}

h5::Group BundleWriter::CreateSection(const std::string& name) {
  KG_CHECK_ARG(!committed_, "bundle already committed");
  KG_CHECK_ARG(!name.empty() && name != "meta", "invalid section name '", name, "'");
  return file_->Root().CreateGroup(name);
}

void BundleWriter::Commit() {
  KG_CHECK_ARG(!committed_, "bundle already committed");
  std::string image(kBundleSealBytes, '\0');  // the user block, then HDF5's image
  image += file_->CloseToImage();
  file_.reset();
  SealBundleImage(image);
  WriteFileAtomically(path_, image);
  committed_ = true;
}

}  // namespace kg
