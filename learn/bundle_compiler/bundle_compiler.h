#pragma once
// The bundle compiler: everything the runtime needs of one object, built
// offline into one model bundle (runtime/bundle): the PPF model (/ppf), the
// grasp database (/grasps), the reaching dynamics learned from the
// demonstrations (/cds) and the collision geometry (/collision). For an
// object declared symmetric about z the runtime cannot know its yaw, so only
// the grasps that hold at every yaw are stored (yaw_robust_grasps.h).
//
//   BundleSource src = BundleSource::Kitchenware("mug", "demos");
//   BundleBuildSummary s = CompileBundle(src, {}, "out/bundles/mug.h5");
//   if (s.cached) ...  // the bundle was up to date: nothing was rebuilt
//
// Caching: the bundle's /meta source_hash is the FNV-1a 64 of the tool and
// schema versions, the object's source (the generator's spec, or the mesh
// file's bytes and the preparation options), every demonstration file (name and
// bytes) and the build parameters. When the target already holds a valid
// bundle with that hash, CompileBundle returns without building. Changing the
// builders' code without changing their parameters does not change the hash:
// pass `force` (or delete the bundle) after such a change.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "grasp_db/database/grasp_database.h"
#include "learn/bundle_compiler/piece_fit.h"
#include "learn/bundle_compiler/shell_convex_pieces.h"
#include "learn/bundle_compiler/yaw_robust_grasps.h"
#include "learn/cds/cds_learner.h"
#include "learn/ppf/ppf_model_builder.h"
#include "models/mesh_preparation.h"
#include "runtime/geometry/symmetry.h"

namespace kg {

// What a bundle is built from: a shipped kitchenware object, or a user's mesh file.
struct BundleSource {
  std::string object;                // shipped object name (MakeKitchenObject), or empty
  std::filesystem::path mesh;        // mesh file (OBJ, PLY, STL), or empty
  MeshPreparationOptions prepare;    // of the mesh file: unit, up, repair, frame
  std::optional<Symmetry> symmetry;  // default: the object's declared one; detected for a mesh
  std::string name;             // bundle object name; default: `object`, or the mesh file's stem
  std::filesystem::path demos;  // folder of reach demonstration CSVs (every *.csv in it)

  static BundleSource Kitchenware(const std::string& object, const std::filesystem::path& demos);
  static BundleSource MeshFile(const std::filesystem::path& mesh,
                               const MeshPreparationOptions& prepare,
                               const std::filesystem::path& demos);
  // False (with a reason) unless exactly one of object and mesh is set and
  // demos is set.
  bool IsValid(std::string* error) const;
};

struct BundleCompilerOptions {
  PpfBuildOptions ppf;            // Drost/symmetric PPF model (mode follows the symmetry)
  GraspDatabaseOptions grasps;    // BADGr + WSG 50 checks + quality
  YawRobustOptions yaw_robust;    // z-symmetric objects keep only grasps that hold at every yaw
  ShellPiecesOptions collision;   // convex pieces of a mesh file (shipped objects bring theirs)
  PieceFitOptions collision_fit;  // the pieces' two-way distances to the surface (every bundle)
  CdsOptions cds;          // reach dynamics from the demonstrations (master, slave, inference)
  std::uint32_t seed = 1;  // every random choice: PPF sampling, grasp database, learning
  bool force = false;      // rebuild even when the target is up to date

  bool IsValid(std::string* error) const;
  // The build parameters as a JSON object (the bundle's build_params; part of the hash).
  std::string ToJson() const;
};

struct BundleBuildSummary {
  std::string name;
  std::string source_hash;  // 16 hex digits
  bool cached = false;      // the target was up to date; nothing was built
  Symmetry symmetry = Symmetry::kNone;
  int triangles = 0;
  int convex_pieces = 0;
  std::string preparation;  // a mesh file's unit, repair and frame (MeshPreparationReport)
  PieceFit collision_fit;   // filled when built: coverage and phantom distances of the pieces
  bool collision_within_tolerance = true;  // false: max_pieces could not follow the surface to
                                           // the split tolerance (the fit says how far)
  int collision_split_groups = 0;          // the decomposition's groups before merging neighbours
  int collision_final_splits = 0;          // pieces split again after its final check
  int collision_evaluations = 0;           // hulls it built and checked
  PpfBuildSummary ppf;                     // filled when built
  GraspDatabaseSummary grasps;             // filled when built
  int grasps_stored = 0;                   // grasps in the bundle (after the yaw-robustness filter)
  int demos = 0;                           // demonstrations used
  CdsSummary cds;                          // filled when built
  double ppf_s = 0, grasps_s = 0, cds_s = 0, collision_s = 0, total_s = 0;  // wall-clock seconds

  // A few lines: what was built, counts and times (or that the bundle was up to date).
  std::string BriefReport() const;
};

// Called at the start of each stage ("source", "ppf", "grasps", "cds",
// "collision", "write") and along long stages with the stage's completed fraction.
using BundleProgress = std::function<void(const std::string& stage, double fraction)>;

// The source hash CompileBundle would record (reads the mesh and demo files).
// Throws as CompileBundle does for unreadable inputs.
std::string BundleSourceHash(const BundleSource& source, const BundleCompilerOptions& options);

// Builds (or finds up to date) the bundle at `output`, written atomically.
// Throws kg::ArgumentError for invalid sources or options and kg::InputError
// naming the file for an unreadable or unusable mesh, a missing or empty
// demos folder, bad demonstration files (not 3-D, malformed), learned
// dynamics that fail the stability verification, or an unwritable target.
BundleBuildSummary CompileBundle(const BundleSource& source, const BundleCompilerOptions& options,
                                 const std::filesystem::path& output,
                                 const BundleProgress& progress = {});

}  // namespace kg
