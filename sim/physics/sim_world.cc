#include "sim/physics/sim_world.h"

#include <mujoco/mujoco.h>

#include <cmath>
#include <cstring>

#include "runtime/common/error.h"
#include "sim/physics/world_mjcf.h"

namespace kg {
namespace {

// Compiles MJCF text from memory through MuJoCo's virtual file system.
mjModel* CompileMjcf(const std::string& xml) {
  const char* kName = "kgrasp_world.xml";
  auto vfs = std::make_unique<mjVFS>();  // large (about 2 MB): keep it off the stack
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), kName, static_cast<int>(xml.size())) != 0) {
    throw InputError("MuJoCo: cannot allocate the in-memory world file");
  }
  const int index = mj_findFileVFS(vfs.get(), kName);
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
  char error[1000] = "";
  mjModel* m = mj_loadXML(kName, vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (!m) throw InputError(std::string("MuJoCo rejected the generated world: ") + error);
  return m;
}

}  // namespace

SimWorld::SimWorld(const Scene& scene, const ArmModel& arm, const SimWorldOptions& options)
    : options_(options), scene_(scene), mjcf_(WorldMjcf(scene, arm, options)) {
  const Pose X_FT_expected = options.gripper.X_GF().inverse();
  KG_CHECK_ARG((arm.X_FT.matrix() - X_FT_expected.matrix()).norm() < 1e-9,
               "the arm's tool frame X_FT must be the gripper's grasp centre "
               "(options.gripper.X_GF().inverse())");
  m_ = CompileMjcf(mjcf_);
  d_ = mj_makeData(m_);
  arm_ = std::make_unique<SimArm>(m_, d_, ArmKinematics(arm), scene.X_WB);
  gripper_ = std::make_unique<SimGripper>(
      m_, d_, options.gripper,
      SimGripperGains{options.finger_kp, options.finger_kd, options.finger_speed});
  for (int i = 0; i < static_cast<int>(scene.objects.size()); ++i) {
    const int b = mj_name2id(m_, mjOBJ_BODY, ObjectBodyName(i).c_str());
    KG_CHECK_ARG(b >= 0, "object body ", i, " missing from the compiled world");
    const int j = m_->body_jntadr[b];
    object_body_.push_back(b);
    object_qpos_.push_back(m_->jnt_qposadr[j]);
    object_dof_.push_back(m_->jnt_dofadr[j]);
  }
  for (const Finger f : {Finger::kA, Finger::kB}) {
    finger_body_[static_cast<int>(f)] = mj_name2id(m_, mjOBJ_BODY, FingerBodyName(f).c_str());
  }
  table_geom_ = mj_name2id(m_, mjOBJ_GEOM, kTableGeomName);
  table_top_geom_ = mj_name2id(m_, mjOBJ_GEOM, kTableTopGeomName);
  arm_->Reset(arm.home);
  gripper_->Reset(options.gripper.max_opening);
  Forward();
}

SimWorld::~SimWorld() {
  arm_.reset();
  gripper_.reset();
  if (d_) mj_deleteData(d_);
  if (m_) mj_deleteModel(m_);
}

void SimWorld::Step() {
  mj_step1(m_, d_);
  arm_->ApplyControl();
  gripper_->ApplyControl();
  mj_step2(m_, d_);
  ++steps_;
}

void SimWorld::StepFor(double seconds) {
  const double t_end = d_->time + seconds - 0.5 * m_->opt.timestep;
  while (d_->time < t_end) Step();
}

void SimWorld::Forward() { mj_forward(m_, d_); }

double SimWorld::time() const { return d_->time; }

Pose SimWorld::ObjectPose(int i) const {
  KG_CHECK_ARG(i >= 0 && i < num_objects(), "object index ", i, " out of range [0, ", num_objects(),
               ")");
  const int b = object_body_[i];
  const mjtNum* p = d_->xpos + 3 * b;
  const mjtNum* q = d_->xquat + 4 * b;
  return MakePose(Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix(),
                  Eigen::Vector3d(p[0], p[1], p[2]));
}

void SimWorld::SetObjectPose(int i, const Pose& X_WO) {
  KG_CHECK_ARG(i >= 0 && i < num_objects(), "object index ", i, " out of range [0, ", num_objects(),
               ")");
  KG_CHECK_ARG(X_WO.matrix().allFinite(), "X_WO is not finite");
  const Eigen::Quaterniond q(X_WO.linear());
  mjtNum* qpos = d_->qpos + object_qpos_[i];
  for (int k = 0; k < 3; ++k) qpos[k] = X_WO.translation()[k];
  qpos[3] = q.w();
  qpos[4] = q.x();
  qpos[5] = q.y();
  qpos[6] = q.z();
  for (int k = 0; k < 6; ++k) d_->qvel[object_dof_[i] + k] = 0.0;
  Forward();
}

double SimWorld::ObjectSpeed(int i) const {
  KG_CHECK_ARG(i >= 0 && i < num_objects(), "object index ", i, " out of range [0, ", num_objects(),
               ")");
  const mjtNum* v =
      d_->qvel + object_dof_[i];  // free joint: linear velocity of the body origin in W first
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

int SimWorld::FingerContacts(int i) const {
  KG_CHECK_ARG(i >= 0 && i < num_objects(), "object index ", i, " out of range [0, ", num_objects(),
               ")");
  int n = 0;
  for (int c = 0; c < d_->ncon; ++c) {
    const mjContact& con = d_->contact[c];
    const int b1 = m_->geom_bodyid[con.geom1], b2 = m_->geom_bodyid[con.geom2];
    const bool finger1 = b1 == finger_body_[0] || b1 == finger_body_[1];
    const bool finger2 = b2 == finger_body_[0] || b2 == finger_body_[1];
    if (finger1 && b2 == object_body_[i]) ++n;
    if (finger2 && b1 == object_body_[i]) ++n;
  }
  return n;
}

int SimWorld::ObjectTableContacts(int i) const {
  KG_CHECK_ARG(i >= 0 && i < num_objects(), "object index ", i, " out of range [0, ", num_objects(),
               ")");
  int n = 0;
  for (int c = 0; c < d_->ncon; ++c) {
    const mjContact& con = d_->contact[c];
    if (con.geom1 == table_top_geom_ && m_->geom_bodyid[con.geom2] == object_body_[i]) ++n;
    if (con.geom2 == table_top_geom_ && m_->geom_bodyid[con.geom1] == object_body_[i]) ++n;
  }
  return n;
}

int SimWorld::RobotTableContacts() const {
  int n = 0;
  for (int c = 0; c < d_->ncon; ++c)
    n += (d_->contact[c].geom1 == table_geom_ || d_->contact[c].geom2 == table_geom_);
  return n;
}

SimWarnings SimWorld::warnings() const {
  SimWarnings w;
  w.contact_full = d_->warning[mjWARN_CONTACTFULL].number;
  w.constraint_full = d_->warning[mjWARN_CNSTRFULL].number;
  w.bad_state = d_->warning[mjWARN_BADQPOS].number + d_->warning[mjWARN_BADQVEL].number +
                d_->warning[mjWARN_BADQACC].number + d_->warning[mjWARN_BADCTRL].number;
  w.inertia = d_->warning[mjWARN_INERTIA].number;
  return w;
}

int SimWorld::nv() const { return m_->nv; }
int SimWorld::nbody() const { return m_->nbody; }

}  // namespace kg
