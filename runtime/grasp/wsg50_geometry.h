#pragma once
// Geometry of the Weiss WSG 50 parallel gripper, shared by the grasp database
// (FCL checks in grasp_db/) and the physics model of the simulated hardware,
// so both use the same numbers.
//
// Tool frame G (see runtime/geometry/pose.h): origin at the grasp centre,
// midway between the two fingertip pads and at the middle of the pads' length;
// z_G = approach direction (the gripper moves along +z_G towards the object,
// the palm lies at negative z_G); x_G = closing direction; y_G = z_G x x_G.
// Finger A sits on the -x_G side and closes along +x_G; finger B sits on the
// +x_G side and closes along -x_G. At opening w the pad faces are at
// x_G = -w/2 (A) and x_G = +w/2 (B).
//
//        z_G ^            tip_z()      ___        ___
//            |                        | A |  G+  | B |   pads: distal pad_length
//            |                        |   |      |   |
//            |       palm_face_z()  __|___|______|___|__
//            |                     |       palm        |  palm_size.z()
//            |                     |___________________|  <- flange F
//            +----> x_G
//
// Values: the stroke (0-110 mm), grip force and mass are WSG 50 datasheet
// figures; the housing size is the datasheet outline (146 x 50 x 72.5 mm,
// rounded); the finger sizes are assumptions for a WSG-FMF sensor finger with
// a flat jaw (60 mm long above the housing, 20 mm wide, 10 mm thick, contact
// on the distal 20 mm).

#include <Eigen/Core>
#include <string>

#include "runtime/geometry/pose.h"
#include "runtime/grasp/oriented_box.h"

namespace kg {

enum class Finger {
  kA = 0,  // on the -x_G side, closes along +x_G
  kB = 1,  // on the +x_G side, closes along -x_G
};

struct Wsg50Geometry {
  double max_opening = 0.110;       // metres between the pad faces (datasheet stroke 110 mm)
  double finger_length = 0.060;     // metres along z_G, palm face to fingertip (assumption)
  double finger_width = 0.020;      // metres along y_G (assumption)
  double finger_thickness = 0.010;  // metres along x_G (assumption)
  double pad_length = 0.020;        // metres: distal part of each finger's inner face that touches
                                    // the object; G's origin is at its middle (assumption)
  Eigen::Vector3d palm_size{0.146, 0.050,
                            0.0725};  // metres along x_G, y_G, z_G (datasheet outline)
  double max_force = 80.0;            // newtons, datasheet grip force
  double mass = 1.2;                  // kilograms, datasheet

  // False (and a message naming the field) for non-positive sizes, a pad
  // longer than the finger, or fingers that do not fit on the palm at full opening.
  bool IsValid(std::string* error) const;

  // z_G of the fingertips' distal faces, metres (= pad_length / 2).
  double tip_z() const { return 0.5 * pad_length; }
  // z_G of the palm face the fingers stand on, metres (negative).
  double palm_face_z() const { return tip_z() - finger_length; }
  // x_G of finger f's pad face at `opening` metres: -opening/2 (A) or +opening/2 (B).
  static double PadFaceX(Finger f, double opening) {
    return f == Finger::kA ? -0.5 * opening : 0.5 * opening;
  }
  // Unit closing direction of finger f in G: +x_G for A, -x_G for B.
  static Eigen::Vector3d ClosingDirection(Finger f) {
    return Eigen::Vector3d(f == Finger::kA ? 1.0 : -1.0, 0.0, 0.0);
  }

  // The palm (housing) as a box in G. `sweep` >= 0 metres extends it along
  // -z_G: the volume the palm sweeps when approaching from `sweep` metres back.
  OrientedBox PalmBox(double sweep = 0.0) const;
  // Finger f as a box in G at `opening` metres (0..max_opening), extended by
  // `sweep` metres along -z_G like PalmBox. Throws kg::ArgumentError for an
  // opening outside [0, max_opening] or a negative sweep.
  OrientedBox FingerBox(Finger f, double opening, double sweep = 0.0) const;
  // Pose of the flange F (centre of the palm's back face, axes parallel to
  // G's) in G: the arm's tool mount, at z_G = palm_face_z() - palm_size.z()
  // (-0.1225 m with the defaults).
  Pose X_GF() const;
};

}  // namespace kg
