#pragma once
// The grasp set of one object: immutable, sorted by score (best first),
// passed by const&. Built by grasp_db/ (BuildGraspDatabase), stored in the
// /grasps section of a bundle (grasp_set_io.h), read by the runtime.

#include <string>
#include <vector>

#include "runtime/grasp/grasp.h"
#include "runtime/grasp/oriented_box.h"

namespace kg {

// How the set was made: what the runtime needs to interpret the grasps.
struct GraspSetInfo {
  std::string gripper = "wsg50";  // gripper model the grasps were checked with
  double max_opening = 0.110;     // metres, the gripper's stroke used when checking
  double friction = 0.5;          // Coulomb coefficient of the antipodal test
  std::string score_kind;         // one line saying what `score` measures
};

class GraspSet {
 public:
  GraspSet() = default;
  // Sorts `grasps` by descending score (stable). Throws kg::ArgumentError
  // naming the grasp and field for: a non-finite value, a rotation that is
  // not orthonormal and right-handed, an opening outside (0, max_opening], a
  // width outside [0, opening], a score outside [0, 1], a negative standoff,
  // a box index out of range, a face outside 0..5, non-unit normals, or
  // friction <= 0.
  GraspSet(std::vector<Grasp> grasps, std::vector<OrientedBox> boxes_O, GraspSetInfo info);

  const std::vector<Grasp>& grasps() const { return grasps_; }
  // BADGr boxes the hypotheses came from; X_FB is the box pose in O.
  const std::vector<OrientedBox>& boxes() const { return boxes_; }
  const GraspSetInfo& info() const { return info_; }
  size_t size() const { return grasps_.size(); }
  bool empty() const { return grasps_.empty(); }
  const Grasp& operator[](size_t i) const { return grasps_[i]; }
  // Number of grasps whose nominal contacts pass the antipodal test.
  size_t CountForceClosure() const;

 private:
  std::vector<Grasp> grasps_;
  std::vector<OrientedBox> boxes_;
  GraspSetInfo info_;
};

}  // namespace kg
