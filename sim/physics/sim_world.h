#pragma once
// The simulated world of a scene: one mjModel (immutable after building)
// and one mjData, stepped together with the simulated arm and gripper.
//
//   SimWorld world(scene, KukaLwr4(Wsg50Geometry().X_GF().inverse()));
//   world.arm().CommandPositions(q);
//   world.gripper().Move(0.0, 20.0);
//   world.StepFor(0.5);
//   const Pose X_WO = world.ObjectPose(0);  // where physics holds object 0
//
// The camera renders the same scene: copy ObjectPose(i) into it (SimCamera::
// SetObjectPose) when it should see the objects where physics holds them.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "runtime/arm/arm_model.h"
#include "sim/physics/sim_arm.h"
#include "sim/physics/sim_gripper.h"
#include "sim/physics/sim_world_options.h"
#include "sim/scene/scene.h"

namespace kg {

// MuJoCo warnings raised since the world was built (counts).
struct SimWarnings {
  std::int64_t contact_full = 0;     // more contacts than nconmax
  std::int64_t constraint_full = 0;  // more constraint rows than njmax
  std::int64_t bad_state = 0;        // NaN/inf in qpos, qvel, qacc or ctrl (the state was reset)
  std::int64_t inertia = 0;          // (near) singular inertia matrix
  std::int64_t total() const { return contact_full + constraint_full + bad_state + inertia; }
};

class SimWorld {
 public:
  // Builds the MJCF of `scene` (WorldMjcf), compiles it, places the arm at
  // arm.home with the gripper open and runs the forward dynamics once. The
  // arm model's tool frame must be the gripper's grasp centre
  // (arm.X_FT = options.gripper.X_GF().inverse()). Throws kg::ArgumentError
  // for invalid inputs and kg::InputError when MuJoCo rejects the model (the
  // message carries MuJoCo's).
  SimWorld(const Scene& scene, const ArmModel& arm, const SimWorldOptions& options = {});
  ~SimWorld();
  SimWorld(const SimWorld&) = delete;
  SimWorld& operator=(const SimWorld&) = delete;

  SimArm& arm() { return *arm_; }
  const SimArm& arm() const { return *arm_; }
  SimGripper& gripper() { return *gripper_; }
  const SimGripper& gripper() const { return *gripper_; }
  const SimWorldOptions& options() const { return options_; }
  // The scene the world was built from (its initial object poses).
  const Scene& scene() const { return scene_; }

  // One physics step of options().timestep seconds (arm gravity
  // compensation and finger controller applied within it).
  void Step();
  // Steps for at least `seconds` of simulated time.
  void StepFor(double seconds);
  // Recomputes positions, contacts and forces without advancing time (after
  // Reset calls or SetObjectPose).
  void Forward();
  double time() const;  // s of simulated time
  std::int64_t steps() const { return steps_; }

  int num_objects() const { return static_cast<int>(object_body_.size()); }
  // X_WO of object i as physics holds it now.
  Pose ObjectPose(int i) const;
  // Teleports object i to X_WO at rest.
  void SetObjectPose(int i, const Pose& X_WO);
  // Linear speed of object i's frame origin, m/s.
  double ObjectSpeed(int i) const;
  // Number of active contacts between object i and the gripper's fingers.
  int FingerContacts(int i) const;
  // Number of active contacts between object i and the table top.
  int ObjectTableContacts(int i) const;
  // Number of active contacts of the robot (arm or gripper) with the table.
  int RobotTableContacts() const;

  SimWarnings warnings() const;
  // The MJCF text the world was built from.
  const std::string& mjcf() const { return mjcf_; }
  // Degrees of freedom and bodies of the compiled model.
  int nv() const;
  int nbody() const;

  // MuJoCo's model and data for callers that need more (read the model only).
  const mjModel_* model() const { return m_; }
  mjData_* data() { return d_; }
  const mjData_* data() const { return d_; }

 private:
  SimWorldOptions options_;
  Scene scene_;
  std::string mjcf_;
  mjModel_* m_ = nullptr;
  mjData_* d_ = nullptr;
  std::unique_ptr<SimArm> arm_;
  std::unique_ptr<SimGripper> gripper_;
  std::vector<int> object_body_;  // body id per object
  std::vector<int> object_qpos_;  // qpos address of each object's free joint
  std::vector<int> object_dof_;   // qvel address of each object's free joint
  int finger_body_[2] = {-1, -1};
  int table_geom_ = -1;
  int table_top_geom_ = -1;
  std::int64_t steps_ = 0;
};

}  // namespace kg
