#include "runtime/pipeline/object_model.h"

#include "runtime/bundle/bundle_reader.h"
#include "runtime/bundle/bundle_sections.h"
#include "runtime/bundle/mesh_section.h"
#include "runtime/common/error.h"
#include "runtime/dynamics/stability_verification.h"
#include "runtime/grasp/grasp_set_io.h"
#include "runtime/ppf/ppf_model_io.h"

namespace kg {
namespace {

// The runtime's check of learned dynamics: the eigenvalue condition (which
// alone proves global asymptotic stability) and lighter sampling than the
// compiler's full verification, so that loading stays quick.
VerificationOptions LoadTimeVerification() {
  VerificationOptions o;
  o.grid_points = 2000;
  o.random_points = 2000;
  o.near_points = 200;
  o.random_starts = 5;
  return o;
}

}  // namespace

ObjectModel LoadObjectModel(const std::filesystem::path& bundle) {
  const BundleReader reader(bundle);
  const std::string file = bundle.string();
  // "<file>:/<section>", the prefix of a section's errors.
  auto where = [&](const char* section) { return file + ":/" + section; };
  if (reader.HasSection(kPpfSection) && !reader.HasSection(kGraspSection)) {
    throw InputError(file +
                     ": a detection-only bundle (no grasps, e.g. built from a point cloud "
                     "with --ppf-only): `kgrasp detect` can use it, grasping needs a "
                     "bundle built from a mesh (`kgrasp bundle build --mesh`)");
  }
  for (const char* section : {kPpfSection, kGraspSection, kCdsSection, kCollisionSection}) {
    if (!reader.HasSection(section)) {
      throw InputError(file + ": bundle has no '" + section +
                       "' section (build it with `kgrasp bundle build`)");
    }
  }
  ObjectModel m;
  m.path = bundle;
  m.meta = reader.meta();
  m.ppf = std::make_shared<const PpfModel>(ReadPpfModel(reader.Section(kPpfSection)));
  if (m.ppf->name() != m.meta.name) {
    throw InputError(where(kPpfSection) + ": model of '" + m.ppf->name() +
                     "', but the bundle holds '" + m.meta.name + "'");
  }
  if (m.ppf->symmetry() != m.meta.symmetry) {
    throw InputError(where(kPpfSection) + ": symmetry '" +
                     std::string(ToString(m.ppf->symmetry())) + "' disagrees with /meta's '" +
                     std::string(ToString(m.meta.symmetry)) + "'");
  }
  m.grasps = std::make_shared<const GraspSet>(ReadGraspSet(reader.Section(kGraspSection)));
  if (m.grasps->empty()) throw InputError(where(kGraspSection) + ": the grasp set is empty");
  m.cds = std::make_shared<const CdsModel>(ReadCdsModel(reader.Section(kCdsSection)));
  const CdsVerificationReport v = VerifyCds(*m.cds, LoadTimeVerification());
  if (!v.passed()) {
    const std::string part = v.failed_part();
    throw InputError(where(kCdsSection) + "/" + part +
                     ": the reach dynamics fail the stability check:\n" + v.part(part).Text());
  }
  m.collision = std::make_shared<const CollisionGeometry>(
      ReadCollisionGeometry(reader.Section(kCollisionSection)));
  if (m.collision->mesh.empty()) {
    throw InputError(where(kCollisionSection) + ": the object mesh is empty");
  }
  if (m.collision->convex_pieces.empty()) {
    throw InputError(where(kCollisionSection) + ": no convex pieces");
  }
  return m;
}

}  // namespace kg
