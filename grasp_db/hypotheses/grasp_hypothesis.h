#pragma once
// Grasp hypotheses from BADGr boxes: for every exposed box face, approach
// along the inward face normal with the fingers closing along either in-face
// axis, at a few depths below the face and offsets along the other in-face
// axis. Optional rim hypotheses put the fingers astride one edge of the face
// (for cavities: a cup's wall, a bowl's rim), upright and tilted about the
// edge (a plate's rim, pinched with one fingertip under it).

#include <string>
#include <vector>

#include "runtime/geometry/pose.h"
#include "runtime/grasp/oriented_box.h"
#include "runtime/grasp/wsg50_geometry.h"

namespace kg {

struct GraspHypothesis {
  Pose X_OG = Pose::Identity();  // tool frame G in O (z_G = approach, x_G = closing)
  double opening = 0.0;          // metres between the pads; may exceed the gripper's stroke
                                 // (such a hypothesis is dropped as too wide)
  int box = -1;                  // source box index
  int face = -1;                 // 2k + (0: +axis k, 1: -axis k)
  bool rim = false;              // fingers astride a face edge rather than the whole box
};

struct HypothesisOptions {
  double clearance = 0.005;      // metres between each open pad and the box side it straddles
  double min_clearance = 0.002;  // metres: a box too wide for `clearance` (a 102 mm can under
                                 // the WSG 50's 110 mm stroke) is straddled with the pads fully
                                 // open when this much is left on each side
  std::vector<double> depths = {0.005, 0.015, 0.030};  // metres from the face to the grasp centre
                                                       // along the approach, each clamped to half
                                                       // the box's depth
  int offsets = 3;             // positions along the other in-face axis (odd)
  double offset_spread = 0.5;  // outermost offset as a fraction of that half extent
  std::vector<double> rim_openings = {0.015, 0.040};  // metres: openings of the rim hypotheses
                                                      // (fingers astride a face edge); empty = none
  std::vector<double> rim_tilts = {0.3, 0.45, 0.6};   // radians: each rim hypothesis also turned by
                                                      // + and - each of these about y_G (the edge's
                                                      // direction), so one fingertip reaches under
                                                      // the edge and the other presses on top, as a
                                                      // thumb and finger pinch a plate's rim
  double hidden_fraction = 0.5;  // a face is hidden (no hypotheses) when at least this
                                 // fraction of probe points just outside it lie in
                                 // other boxes
  bool IsValid(std::string* error) const;
};

struct HypothesisSet {
  std::vector<GraspHypothesis> hypotheses;
  int exposed_faces = 0;
  int hidden_faces = 0;
};

// Hypotheses for `boxes_O` (object frame) for a gripper whose stroke is
// `max_opening` metres. Throws kg::ArgumentError for invalid options.
HypothesisSet GenerateHypotheses(const std::vector<OrientedBox>& boxes_O,
                                 const HypothesisOptions& options,
                                 double max_opening = Wsg50Geometry().max_opening);

}  // namespace kg
