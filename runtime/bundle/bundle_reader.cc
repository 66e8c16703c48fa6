#include "runtime/bundle/bundle_reader.h"

#include "runtime/bundle/bundle_seal.h"
#include "runtime/common/error.h"

namespace kg {
namespace {

// HDF5 parses only files whose seal holds.
h5::File OpenSealed(const std::filesystem::path& path) {
  VerifyBundleSeal(path);
  return h5::File::OpenReadOnly(path.string());
}

}  // namespace

BundleReader::BundleReader(const std::filesystem::path& path)
    : path_(path), file_(OpenSealed(path)) {
  const h5::Group root = file_.Root();
  if (!root.IsGroup("meta"))
    throw InputError(path.string() + ": not a kgrasp bundle (no /meta group)");
  const h5::Group m = root.OpenGroup("meta");
  meta_.schema_version = m.GetInt("schema_version");
  if (meta_.schema_version != kBundleSchemaVersion) {
    throw InputError(path.string() + ": unsupported bundle schema version " +
                     std::to_string(meta_.schema_version) + " (this kgrasp reads version " +
                     std::to_string(kBundleSchemaVersion) + ")");
  }
  meta_.name = m.GetString("name");
  if (meta_.name.empty()) throw InputError(m.Where() + ": empty object name");
  meta_.units = m.GetString("units");
  if (meta_.units != "m")
    throw InputError(m.Where() + ": units must be 'm', got '" + meta_.units + "'");
  const std::string sym = m.GetString("symmetry");
  const auto parsed = ParseSymmetry(sym);
  if (!parsed)
    throw InputError(m.Where() + ": unknown symmetry '" + sym + "' (expected 'z' or 'none')");
  meta_.symmetry = *parsed;
  meta_.tool_version = m.GetString("tool_version");
  meta_.build_params = m.GetString("build_params");
  meta_.seed = m.GetInt("seed");
  meta_.source_hash = m.GetString("source_hash");
  meta_.created_utc = m.GetString("created_utc");
}

bool BundleReader::HasSection(const std::string& name) const { return file_.Root().IsGroup(name); }

h5::Group BundleReader::Section(const std::string& name) const {
  if (!HasSection(name))
    throw InputError(path_.string() + ": bundle has no '" + name + "' section");
  return file_.Root().OpenGroup(name);
}

std::vector<std::string> BundleReader::Sections() const {
  std::vector<std::string> out;
  const h5::Group root = file_.Root();
  for (const auto& c : root.Children()) {
    if (c != "meta" && root.IsGroup(c)) out.push_back(c);
  }
  return out;
}

}  // namespace kg
