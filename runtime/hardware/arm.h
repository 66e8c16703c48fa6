#pragma once
// Hardware interface: a 7-DOF arm under joint position control (the KUKA
// LWR's joint-impedance mode). The simulated arm implements it.

#include <Eigen/Core>

#include "runtime/geometry/pose.h"

namespace kg {

inline constexpr int kArmDof = 7;
using JointVector = Eigen::Matrix<double, kArmDof, 1>;  // radians or rad/s

// What the arm's controller did with a joint command.
enum class CommandStatus {
  kAccepted,  // the controller tracks it
  kRefused,   // not taken (a dropped command packet, the robot not in command mode):
              // the arm keeps tracking the last accepted command
};

struct JointLimits {
  JointVector lower;         // rad
  JointVector upper;         // rad
  JointVector max_velocity;  // rad/s
};

class Arm {
 public:
  virtual ~Arm() = default;
  virtual const JointLimits& limits() const = 0;
  // Measured joint positions (rad) and velocities (rad/s).
  virtual JointVector positions() const = 0;
  virtual JointVector velocities() const = 0;
  // Commands joint positions (rad); the controller tracks them unless it
  // refuses the command.
  virtual CommandStatus CommandPositions(const JointVector& q) = 0;
  // X_WT: the tool frame (grasp centre between the fingertips; z = approach,
  // x = closing direction) in the world, for joint positions q.
  virtual Pose ForwardKinematics(const JointVector& q) const = 0;
};

}  // namespace kg
