#pragma once
// The flags of a user's mesh file, shared by `mesh info`, `graspdb build` and
// `bundle build --mesh` so that the three read, repair and frame a file alike:
// --units m|mm|cm|in|auto, --scale S, --up x|y|z|-x|-y|-z|auto,
// --symmetry z|none|auto, --no-wrap.

#include <CLI/CLI.hpp>
#include <string>

namespace kg {
struct MeshPreparationOptions;
}

namespace kg::cli {

struct MeshFlags {
  std::string units = "auto";
  double scale = 0.0;
  std::string up = "auto";
  std::string symmetry = "auto";
  bool no_wrap = false;

  // Adds the flags to `app`.
  void Add(CLI::App& app);
  MeshPreparationOptions ToOptions() const;
};

}  // namespace kg::cli
