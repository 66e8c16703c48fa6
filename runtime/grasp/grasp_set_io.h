#pragma once
// The /grasps section of a model bundle (kGraspSection, bundle_sections.h):
// its writer and its reader, which validates every dataset.
//
// Layout (schema version 1). N grasps sorted by descending score, B boxes;
// matrices are (rows x cols) float64 unless stated; all in the object frame
// O, metres:
//   @gripper       string  "wsg50"
//   @max_opening   float64 gripper stroke used when checking, metres
//   @friction      float64 Coulomb coefficient of the antipodal test
//   @score_kind    string  what `score` measures
//   @count         int64   N
//   box_center      (B x 3)  box centres
//   box_rotation    (B x 9)  R_OB row-major (columns of R_OB = box axes)
//   box_half_extent (B x 3)  half sizes along the box axes
//   p_OG            (N x 3)  grasp centre (origin of the tool frame G)
//   R_OG            (N x 9)  rotation of G row-major: column 0 = closing x_G,
//                            column 2 = approach z_G
//   approach        (N x 3)  unit approach direction z_G (= column 2 of R_OG)
//   standoff        (N)      pre-grasp distance back along -z_G
//   opening         (N)      finger opening while approaching, (0, max_opening]
//   width           (N)      distance between the contacts along x_G
//   contact_a       (N x 3)  first contact of finger A (the -x_G finger)
//   contact_b       (N x 3)  first contact of finger B (the +x_G finger)
//   normal_a        (N x 3)  outward unit surface normal at contact_a
//   normal_b        (N x 3)  outward unit surface normal at contact_b
//   score           (N)      quality in [0, 1], non-increasing
//   force_closure   (N)      uint8, 1 when the nominal contacts pass the antipodal test
//   box             (N)      int32 index of the source box
//   face            (N)      int32 box face 2k + (0: +axis k, 1: -axis k)
//   shift           (N)      signed shift along x_G applied by the one-fingertip rule

#include "runtime/bundle/h5.h"
#include "runtime/grasp/grasp_set.h"

namespace kg {

// Writes `grasps` into `section`, the (empty) group from
// BundleWriter::CreateSection(kGraspSection), in the layout above.
void WriteGraspSet(h5::Group& section, const GraspSet& grasps);

// Reads the layout above. Throws kg::InputError naming the file and dataset for a missing or
// mis-shaped dataset, non-finite values, an unknown gripper, an approach that
// disagrees with R_OG, scores out of order, or any GraspSet invariant.
GraspSet ReadGraspSet(const h5::Group& section);

}  // namespace kg
