#pragma once
// One object as the runtime knows it: everything read from its model bundle
// and nothing else. Each learned artifact is loaded once and held as
// std::shared_ptr<const T>: immutable, never copied, shared by whoever needs
// it (the detector holds the PPF models; a copy of an ObjectModel shares
// them all).

#include <filesystem>
#include <memory>

#include "runtime/bundle/bundle_meta.h"
#include "runtime/dynamics/cds_model.h"
#include "runtime/geometry/collision_geometry.h"
#include "runtime/grasp/grasp_set.h"
#include "runtime/ppf/ppf_model.h"

namespace kg {

struct ObjectModel {
  std::filesystem::path path;              // the bundle file it was read from
  BundleMeta meta;                         // name, symmetry, provenance
  std::shared_ptr<const PpfModel> ppf;     // pose detection model, object frame O
  std::shared_ptr<const GraspSet> grasps;  // WSG 50 grasps, O, best first (never empty)
  std::shared_ptr<const CdsModel> cds;     // reach dynamics in the grasp frame, m (verified stable)
  std::shared_ptr<const CollisionGeometry> collision;  // mesh and convex pieces, O, metres

  const std::string& name() const { return meta.name; }
  Symmetry symmetry() const { return meta.symmetry; }
};

// Reads and validates every section the runtime needs. Throws kg::InputError
// naming the file for anything BundleReader or a section reader rejects, a
// missing section, a PPF model of another object or symmetry than /meta
// says, an empty grasp set, reach dynamics that fail the stability
// verification, an empty collision mesh or no convex pieces.
ObjectModel LoadObjectModel(const std::filesystem::path& bundle);

}  // namespace kg
