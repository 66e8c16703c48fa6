#pragma once
// The shipped kitchenware: a deterministic procedural catalogue of a mug with
// a handle, a wine glass (foot, stem, bowl), a soda can, a tapered cup, a bowl
// and a plate. Real sizes in metres; object frame O has its z axis on the
// symmetry axis and its origin on the axis at the object's bottom (z = 0 is
// the surface it stands on). Every mesh is closed, 2-manifold and outward
// oriented; hollow objects have real cavities with wall thickness.
//
// The mug and its handle: the handle sits on the +x side (theta = 0) and is
// part of the one closed surface (genus 1). The mug is declared symmetric
// about z (Symmetry::kContinuousZ) so that it gets the paper's detector for
// rotationally symmetric objects (redundant surflet pairs discarded, yaw
// collapsed before clustering): the body of revolution is 94 % of its
// surface, so detection recovers the position and the axis, and the yaw comes
// out arbitrary. The grasps the runtime prefers approach from above (most
// opposite the table normal) and close on the rim, where yaw matters little.
// Known limitation: nothing downstream knows where the handle is, so a grasp
// may be planned on the handle's side (the handle's top is 19 mm below the
// rim). See KitchenObject::symmetry_note.

#include <string>
#include <vector>

#include "runtime/geometry/collision_geometry.h"
#include "runtime/geometry/symmetry.h"
#include "runtime/geometry/triangle_mesh.h"

namespace kg {

struct KitchenObject {
  std::string name;                         // "mug", "wine_glass", ...
  std::string description;                  // one line, with the main sizes
  TriangleMesh mesh;                        // closed outward surface, object frame O, metres
  std::vector<TriangleMesh> convex_pieces;  // convex solids, O, metres; their union
                                            // approximates the solid, cavities open
  Symmetry symmetry = Symmetry::kContinuousZ;
  std::string symmetry_note;      // how departures from the declared symmetry are treated
  double analytic_volume = 0.0;   // cubic metres, of the ideal (smooth) solid
  double nominal_diameter = 0.0;  // metres, largest diameter of the body of revolution
  double height = 0.0;            // metres, top of the object above z = 0
  // Points in the object's cavities (O, metres): outside the solid and
  // outside every convex piece. Empty for solid objects.
  std::vector<Eigen::Vector3d> cavity_probes;
  std::string spec_json;  // the generator's parameters (a JSON object)
  std::string spec_hash;  // FNV-1a 64 of spec_json, 16 hex digits (bundle source_hash)

  CollisionGeometry collision() const { return {mesh, convex_pieces}; }
};

// The catalogue's names, in a fixed order:
// mug, wine_glass, soda_can, tapered_cup, bowl, plate.
std::vector<std::string> KitchenwareNames();

// Builds one object (deterministic: the same name gives the same bits).
// Throws kg::ArgumentError listing the valid names for an unknown name.
KitchenObject MakeKitchenObject(const std::string& name);

}  // namespace kg
