#include "grasp_db/hypotheses/object_ray_caster.h"

#include "runtime/raycast/ray_caster.h"

namespace kg {
namespace {

constexpr int kMaxCrossings = 10000;  // bound on surface crossings followed along one ray
constexpr double kStep = 1e-6;        // metres past a hit before casting again

}  // namespace

ObjectRayCaster::ObjectRayCaster(const TriangleMesh& mesh_O)
    : caster_(std::make_unique<RayCaster>()) {
  caster_->AddMesh(mesh_O, Pose::Identity());
  caster_->Commit();
  normals_O_.resize(3, mesh_O.num_faces());
  for (Eigen::Index f = 0; f < mesh_O.num_faces(); ++f) {
    const Eigen::Vector3d n = mesh_O.face_cross(f);
    normals_O_.col(f) = n.norm() > 0.0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::Zero();
  }
}

ObjectRayCaster::~ObjectRayCaster() = default;

std::optional<SurfaceHit> ObjectRayCaster::Cast(const Eigen::Vector3d& origin_O,
                                                const Eigen::Vector3d& dir_O, double max_t) const {
  const RayHit h = caster_->Cast(origin_O.cast<float>(), dir_O.cast<float>(), 0.0f);
  if (!h.hit() || h.t > max_t) return std::nullopt;
  SurfaceHit out;
  out.t = h.t;
  out.p_O = origin_O + out.t * dir_O;
  out.n_O = normals_O_.col(h.face);
  return out;
}

int ObjectRayCaster::CrossingNumber(const Eigen::Vector3d& origin_O,
                                    const Eigen::Vector3d& dir_O) const {
  const Eigen::Vector3f o = origin_O.cast<float>(), d = dir_O.cast<float>();
  int count = 0;
  float t_near = 0.0f;
  for (int k = 0; k < kMaxCrossings; ++k) {
    const RayHit h = caster_->Cast(o, d, t_near);
    if (!h.hit()) break;
    const double side = normals_O_.col(h.face).dot(dir_O);
    count += side > 0.0 ? 1 : (side < 0.0 ? -1 : 0);
    t_near = h.t + static_cast<float>(kStep + 1e-6 * h.t);
  }
  return count;
}

bool ObjectRayCaster::IsInside(const Eigen::Vector3d& p_O) const {
  static const Eigen::Vector3d kDirs[3] = {Eigen::Vector3d(0.5773, 0.5774, 0.5774).normalized(),
                                           Eigen::Vector3d(-0.8017, 0.2673, 0.5345).normalized(),
                                           Eigen::Vector3d(0.1543, -0.9258, 0.3443).normalized()};
  const bool first = CrossingNumber(p_O, kDirs[0]) > 0;
  const bool second = CrossingNumber(p_O, kDirs[1]) > 0;
  if (first == second) return first;
  return CrossingNumber(p_O, kDirs[2]) > 0;
}

}  // namespace kg
