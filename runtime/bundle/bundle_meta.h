#pragma once
// The /meta group of a model bundle: what the object is and how the bundle
// was built. Schema version 1 layout (all attributes on /meta):
//   name            string   object name, e.g. "mug"
//   units           string   always "m" inside a bundle (imports convert)
//   symmetry        string   "z" (continuous about object z) or "none"
//   schema_version  int64    kBundleSchemaVersion
//   tool_version    string   kgrasp version that wrote the bundle
//   build_params    string   JSON object of the parameters used
//   seed            int64    seed of every random choice made while building
//   source_hash     string   FNV-1a 64 of the source (mesh file or generator spec)
//   created_utc     string   ISO 8601 creation time
// Sections (groups) other issues fill: /ppf, /grasps, /cds, /collision.

#include <cstdint>
#include <string>

#include "runtime/geometry/symmetry.h"

namespace kg {

inline constexpr std::int64_t kBundleSchemaVersion = 1;
inline constexpr const char* kToolVersion = "0.1.0";

struct BundleMeta {
  std::string name;
  std::string units = "m";
  Symmetry symmetry = Symmetry::kNone;
  std::int64_t schema_version = kBundleSchemaVersion;
  std::string tool_version = kToolVersion;
  std::string build_params = "{}";  // JSON object
  std::int64_t seed = 0;
  std::string source_hash;
  std::string created_utc;  // filled by BundleWriter when empty
};

// Current time as "YYYY-MM-DDTHH:MM:SSZ".
std::string UtcNowIso8601();

}  // namespace kg
