#include "runtime/pipeline/object_model.h"

#include "runtime/bundle/bundle_reader.h"
#include "runtime/bundle/mesh_section.h"
#include "runtime/common/error.h"
#include "runtime/dynamics/stability_verification.h"
#include "runtime/grasp/grasp_set_reader.h"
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
  for (const char* section : {"ppf", kGraspSectionName, "cds", "collision"}) {
    if (!reader.HasSection(section)) {
      throw InputError(file + ": bundle has no '" + section + "' section (build it with `kgrasp bundle build`)");
    }
  }
  ObjectModel m;
  m.path = bundle;
  m.meta = reader.meta();
  m.ppf = std::make_shared<const PpfModel>(ReadPpfModel(reader.Section("ppf")));
  if (m.ppf->name() != m.meta.name) {
    throw InputError(file + ":/ppf: model of '" + m.ppf->name() + "', but the bundle holds '" + m.meta.name + "'");
  }
  if (m.ppf->symmetry() != m.meta.symmetry) {
    throw InputError(file + ":/ppf: symmetry '" + std::string(ToString(m.ppf->symmetry())) + "' disagrees with /meta's '" +
                     std::string(ToString(m.meta.symmetry)) + "'");
  }
  m.grasps = ReadGraspSet(reader.Section(kGraspSectionName));
  if (m.grasps.empty()) throw InputError(file + ":/" + kGraspSectionName + ": the grasp set is empty");
  m.cds = ReadCdsModel(reader.Section("cds"));
  const CdsVerificationReport v = VerifyCds(m.cds, LoadTimeVerification());
  if (!v.passed()) {
    const std::string part = v.failed_part();
    throw InputError(file + ":/cds/" + part + ": the reach dynamics fail the stability check:\n" +
                     v.part(part).Text());
  }
  m.collision = ReadCollisionGeometry(reader.Section("collision"));
  if (m.collision.mesh.empty()) throw InputError(file + ":/collision: the object mesh is empty");
  if (m.collision.convex_pieces.empty()) throw InputError(file + ":/collision: no convex pieces");
  return m;
}

}  // namespace kg
