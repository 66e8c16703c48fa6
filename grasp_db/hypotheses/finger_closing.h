#pragma once
// Closing one WSG 50 finger onto the object: rays cast from a grid of points
// on the finger's pad along its closing direction. The finger stops at the
// first hit; with a compliant pad every ray whose hit lies within
// `compliance` of that travel touches too, and the contact is the centroid of
// those hits with their mean normal (a flat pad on a concave wall touches at
// both edges, and its contact lies between them).

#include <optional>
#include <string>

#include "grasp_db/hypotheses/object_ray_caster.h"
#include "runtime/geometry/pose.h"
#include "runtime/grasp/wsg50_geometry.h"

namespace kg {

struct PadRays {
  int across = 3;             // rays across the pad width (y_G)
  int along = 3;              // rays along the pad length (z_G)
  double inset = 0.1;         // fraction of the pad's width/length kept free at its borders
  double compliance = 0.001;  // metres the pad's surface yields: hits this close to the
                              // first one belong to the contact patch

  bool IsValid(std::string* error) const;
};

struct FingerContact {
  Eigen::Vector3d p_O =
      Eigen::Vector3d::Zero();  // centroid of the contact patch (within the
                                // patch's sag of the surface), object frame, metres
  Eigen::Vector3d n_O =
      Eigen::Vector3d::UnitX();  // unit mean outward surface normal over the patch, O
  double travel = 0.0;           // metres the pad moved before first touching
  int patch = 0;                 // pad rays in the contact patch
};

// The two first contacts when both fingers close, and the distance between
// them along x_G.
struct ContactPair {
  FingerContact a;                                       // finger A (-x_G side)
  FingerContact b;                                       // finger B (+x_G side)
  double width = 0.0;                                    // (b.p_O - a.p_O) . x_G, metres
  Eigen::Vector3d squeeze_O = Eigen::Vector3d::UnitX();  // x_G in O: the direction A pushes along
};

// Finger f of the gripper at X_OG, opened to `opening` metres, closing until
// its pad touches (first hit within `max_travel` metres over the pad's rays,
// with its compliant patch), or nullopt when the pad closes on nothing.
std::optional<FingerContact> CloseFinger(const ObjectRayCaster& rays, const Wsg50Geometry& gripper,
                                         const Pose& X_OG, double opening, Finger f,
                                         double max_travel, const PadRays& pad = {});

// Both fingers closing independently (the arm yields to the first touch):
// nullopt when either pad closes on nothing within the opening or the
// contacts are not in order along x_G (width <= 0).
std::optional<ContactPair> CloseGripper(const ObjectRayCaster& rays, const Wsg50Geometry& gripper,
                                        const Pose& X_OG, double opening, const PadRays& pad = {});

}  // namespace kg
