#include "runtime/raycast/ray_caster.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "runtime/common/error.h"

namespace kg {
namespace {

constexpr int kPacket = 8;

// Throws when the device reports an error (out of memory, bad call).
void CheckDevice(RTCDevice device, const char* what) {
  const RTCError err = rtcGetDeviceError(device);
  if (err != RTC_ERROR_NONE) {
    throw std::runtime_error(std::string("RayCaster: Embree error ") + std::to_string(err) +
                             " in " + what);
  }
}

}  // namespace

struct RayCaster::Impl {
  struct Mesh {
    RTCScene scene = nullptr;        // the mesh's own hierarchy, frame M
    RTCGeometry instance = nullptr;  // its placement in the top-level scene
    Eigen::Matrix3Xf normals_M;      // (3 x F) unit face normals, frame M
    Pose X_WM = Pose::Identity();
    Eigen::Matrix3f R_WM = Eigen::Matrix3f::Identity();
  };

  RTCDevice device = nullptr;
  RTCScene top = nullptr;
  std::vector<Mesh> meshes;
  bool dirty = true;
  bool committed = false;

  Impl() {
    device = rtcNewDevice(nullptr);
    if (device == nullptr) throw std::runtime_error("RayCaster: cannot create an Embree device");
    top = rtcNewScene(device);
    rtcSetSceneBuildQuality(top, RTC_BUILD_QUALITY_LOW);
    rtcSetSceneFlags(top, RTC_SCENE_FLAG_DYNAMIC);
    CheckDevice(device, "rtcNewScene");
  }
  ~Impl() {
    rtcReleaseScene(top);
    for (Mesh& m : meshes) rtcReleaseScene(m.scene);
    rtcReleaseDevice(device);
  }

  void SetTransform(Mesh& m) {
    const Eigen::Matrix<float, 3, 4> xfm = m.X_WM.matrix().topRows<3>().cast<float>();
    rtcSetGeometryTransform(m.instance, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, xfm.data());
    rtcCommitGeometry(m.instance);
    m.R_WM = m.X_WM.linear().cast<float>();
  }

  RayHit ToHit(const RTCHit& h, float t) const {
    RayHit out;
    if (h.geomID == RTC_INVALID_GEOMETRY_ID) return out;
    out.t = t;
    out.mesh = static_cast<int>(h.instID[0]);
    out.face = static_cast<int>(h.primID);
    const Mesh& m = meshes[out.mesh];
    out.n_W = m.R_WM * m.normals_M.col(out.face);
    return out;
  }
};

RayCaster::RayCaster() : impl_(std::make_unique<Impl>()) {}
RayCaster::~RayCaster() = default;

int RayCaster::AddMesh(const TriangleMesh& mesh_M, const Pose& X_WM) {
  KG_CHECK_ARG(!mesh_M.empty(), "mesh has no faces");
  KG_CHECK_ARG(mesh_M.vertices.allFinite(), "mesh has non-finite vertices");
  KG_CHECK_ARG(mesh_M.faces.minCoeff() >= 0 && mesh_M.faces.maxCoeff() < mesh_M.num_vertices(),
               "face index out of range [0, ", mesh_M.num_vertices(), ")");
  RTCDevice device = impl_->device;
  Impl::Mesh m;
  m.scene = rtcNewScene(device);
  rtcSetSceneBuildQuality(m.scene, RTC_BUILD_QUALITY_HIGH);
  RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0,
                                                        RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                        mesh_M.num_vertices()));
  auto* f = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), mesh_M.num_faces()));
  CheckDevice(device, "rtcSetNewGeometryBuffer");
  for (Eigen::Index i = 0; i < mesh_M.num_vertices(); ++i) {
    for (int k = 0; k < 3; ++k) v[3 * i + k] = static_cast<float>(mesh_M.vertices(k, i));
  }
  m.normals_M.resize(3, mesh_M.num_faces());
  for (Eigen::Index i = 0; i < mesh_M.num_faces(); ++i) {
    for (int k = 0; k < 3; ++k) f[3 * i + k] = static_cast<unsigned>(mesh_M.faces(k, i));
    const Eigen::Vector3d n = mesh_M.face_cross(i);
    const double len = n.norm();
    m.normals_M.col(i) =
        (len > 0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d::Zero()).cast<float>();
  }
  rtcCommitGeometry(geom);
  rtcAttachGeometry(m.scene, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(m.scene);
  CheckDevice(device, "building a mesh hierarchy");

  m.instance = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_INSTANCE);
  rtcSetGeometryInstancedScene(m.instance, m.scene);
  m.X_WM = X_WM;
  impl_->SetTransform(m);
  const unsigned id = rtcAttachGeometry(impl_->top, m.instance);
  rtcReleaseGeometry(m.instance);  // the top-level scene keeps it alive
  CheckDevice(device, "adding an instance");
  KG_CHECK_ARG(id == impl_->meshes.size(), "unexpected Embree geometry id ", id);
  impl_->meshes.push_back(std::move(m));
  impl_->dirty = true;
  return static_cast<int>(id);
}

void RayCaster::SetPose(int id, const Pose& X_WM) {
  KG_CHECK_ARG(id >= 0 && id < num_meshes(), "mesh id ", id, " out of range [0, ", num_meshes(),
               ")");
  Impl::Mesh& m = impl_->meshes[id];
  m.X_WM = X_WM;
  impl_->SetTransform(m);
  impl_->dirty = true;
}

const Pose& RayCaster::pose(int id) const {
  KG_CHECK_ARG(id >= 0 && id < num_meshes(), "mesh id ", id, " out of range [0, ", num_meshes(),
               ")");
  return impl_->meshes[id].X_WM;
}

int RayCaster::num_meshes() const { return static_cast<int>(impl_->meshes.size()); }

void RayCaster::Commit() {
  if (!impl_->dirty) return;
  rtcCommitScene(impl_->top);
  CheckDevice(impl_->device, "rtcCommitScene");
  impl_->dirty = false;
  impl_->committed = true;
}

RayHit RayCaster::Cast(const Eigen::Vector3f& origin_W, const Eigen::Vector3f& direction_W,
                       float t_near) const {
  KG_CHECK_ARG(impl_->committed && !impl_->dirty, "call Commit() after AddMesh/SetPose");
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh;
  rh.ray.org_x = origin_W.x();
  rh.ray.org_y = origin_W.y();
  rh.ray.org_z = origin_W.z();
  rh.ray.dir_x = direction_W.x();
  rh.ray.dir_y = direction_W.y();
  rh.ray.dir_z = direction_W.z();
  rh.ray.tnear = t_near;
  rh.ray.tfar = std::numeric_limits<float>::infinity();
  rh.ray.time = 0.0f;
  rh.ray.mask = 0xFFFFFFFFu;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->top, &context, &rh);
  return impl_->ToHit(rh.hit, rh.ray.tfar);
}

void RayCaster::CastFan(const Eigen::Vector3f& origin_W, const float* directions_W, int n,
                        RayHit* hits, float t_near) const {
  KG_CHECK_ARG(impl_->committed && !impl_->dirty, "call Commit() after AddMesh/SetPose");
  KG_CHECK_ARG(n >= 0, "n must be non-negative, got ", n);
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  alignas(32) RTCRayHit8 rh;
  alignas(32) int valid[kPacket];
  for (int start = 0; start < n; start += kPacket) {
    const int count = std::min(kPacket, n - start);
    for (int k = 0; k < kPacket; ++k) {
      const bool on = k < count;
      valid[k] = on ? -1 : 0;
      const float* d = directions_W + 3 * (start + (on ? k : 0));
      rh.ray.org_x[k] = origin_W.x();
      rh.ray.org_y[k] = origin_W.y();
      rh.ray.org_z[k] = origin_W.z();
      rh.ray.dir_x[k] = d[0];
      rh.ray.dir_y[k] = d[1];
      rh.ray.dir_z[k] = d[2];
      rh.ray.tnear[k] = t_near;
      rh.ray.tfar[k] = std::numeric_limits<float>::infinity();
      rh.ray.time[k] = 0.0f;
      rh.ray.mask[k] = 0xFFFFFFFFu;
      rh.ray.id[k] = static_cast<unsigned>(k);
      rh.ray.flags[k] = 0;
      rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
      rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
    }
    rtcIntersect8(valid, impl_->top, &context, &rh);
    for (int k = 0; k < count; ++k) {
      RTCHit h;
      h.geomID = rh.hit.geomID[k];
      h.primID = rh.hit.primID[k];
      h.instID[0] = rh.hit.instID[0][k];
      hits[start + k] = impl_->ToHit(h, rh.ray.tfar[k]);
    }
  }
}

}  // namespace kg
