#pragma once
// One grasp of an object by the WSG 50, as stored in a grasp set.
//
// Executing it: open the fingers to `opening`, place the tool frame at the
// pre-grasp pose X_OP = X_OG * Translation(-standoff * z), move along +z_G to
// X_OG, close until the fingers stop on the object, lift. All quantities are
// in the object frame O (z = symmetry axis, origin on the axis at the bottom)
// and in metres; frames G and fingers A/B as in runtime/grasp/wsg50_geometry.h.

#include <Eigen/Core>

#include "runtime/geometry/pose.h"

namespace kg {

struct Grasp {
  Pose X_OG = Pose::Identity();  // tool frame G in O: origin at the grasp centre,
                                 // z_G = approach, x_G = closing direction
  double standoff = 0.0;         // metres back along -z_G to the pre-grasp pose
  double opening = 0.0;          // metres between the pads while approaching, in (0, max_opening]
  double width = 0.0;            // metres between the two contacts along x_G (<= opening)
  Eigen::Vector3d contact_a_O = Eigen::Vector3d::Zero();  // where finger A first touches, O, metres
  Eigen::Vector3d contact_b_O = Eigen::Vector3d::Zero();  // where finger B first touches, O, metres
  Eigen::Vector3d normal_a_O =
      Eigen::Vector3d::UnitX();  // outward unit surface normal at contact A, O
  Eigen::Vector3d normal_b_O =
      Eigen::Vector3d::UnitX();  // outward unit surface normal at contact B, O
  double score = 0.0;  // quality in [0, 1], higher is better (see the grasp set's score_kind)
  bool force_closure = false;  // the nominal contacts pass the antipodal test at the set's friction
  int box = -1;                // index of the BADGr box the hypothesis came from
  int face = -1;               // face of that box: 2k + (0 for +axis k, 1 for -axis k), k = 0..2
  double shift = 0.0;          // metres the one-fingertip rule moved the gripper along x_G (signed)

  // Unit approach direction z_G in O (the gripper moves along it).
  Eigen::Vector3d approach_O() const { return X_OG.linear().col(2); }
  // Unit closing direction x_G in O.
  Eigen::Vector3d closing_O() const { return X_OG.linear().col(0); }
  // Pre-grasp pose X_OP (tool frame `standoff` metres back along -z_G).
  Pose X_OP() const { return X_OG * Translation(Eigen::Vector3d(0.0, 0.0, -standoff)); }
};

}  // namespace kg
