#pragma once
// A user's mesh file made ready for the builders, in one call shared by
// `mesh info`, `graspdb build` and `bundle build --mesh`:
//   import (mesh_import.h) -> unit (given, or guessed from the size) ->
//   repair into a closed surface (repair/mesh_repair.h) -> object frame O
//   (object_frame.h: up axis, axis of revolution, symmetry, centring) ->
//   the mesh in O.
// Kitchenware is 2 cm to 60 cm across (largest bounding-box side); a size
// outside that range in the unit given is an error naming the unit that
// would fit, and no unit fits an auto guess is an error asking for --scale.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "models/mesh_import.h"
#include "models/object_frame.h"
#include "models/repair/mesh_repair.h"

namespace kg {

struct MeshPreparationOptions {
  std::optional<MeshUnits> units;       // empty: guessed from the size (auto)
  double scale = 0.0;                   // metres per file unit when > 0 (overrides units)
  std::optional<Eigen::Vector3d> up_F;  // unit, file frame; empty: found (auto)
  std::optional<Symmetry> symmetry;     // empty: detected (auto)
  double min_size = 0.02;               // metres: smallest plausible largest side
  double max_size = 0.60;               // metres: largest plausible largest side
  MeshRepairOptions repair;
  ObjectFrameOptions frame;  // its up_F and symmetry are set from the fields above
  bool IsValid(std::string* error) const;
  // The options as a JSON object (part of a bundle's source hash).
  std::string ToJson() const;
};

struct MeshPreparationReport {
  MeshImportReport import;     // the file as read, in its own units
  std::string units;           // "m", "mm", "cm", "in" or "scale"
  double metres_per_unit = 1;  // applied
  bool units_guessed = false;
  std::string units_reason;  // how the unit was chosen, e.g. "largest side 165 -> mm (0.165 m)"
  double largest_side = 0;   // metres, after scaling
  MeshRepairReport repair;
  ObjectFrameResult frame;
  double seconds = 0;

  // What was done, a few lines (unit, repair, frame).
  std::string BriefReport() const;
  // The whole report as a JSON object (recorded in bundles' build_params).
  std::string ToJson() const;
};

struct PreparedMesh {
  TriangleMesh mesh;  // closed, outward, metres, object frame O
  Symmetry symmetry = Symmetry::kNone;
  MeshPreparationReport report;
};

// "x", "y", "z", "-x", "-y", "-z" -> unit vector; "auto" -> empty. Throws
// kg::ArgumentError otherwise.
std::optional<Eigen::Vector3d> ParseUpAxis(const std::string& text);

// Throws kg::InputError naming the file for an unreadable file (ImportMesh),
// an implausible size, or a mesh the repair cannot close; kg::ArgumentError
// for invalid options.
PreparedMesh PrepareMesh(const std::filesystem::path& path,
                         const MeshPreparationOptions& options = {});

}  // namespace kg
