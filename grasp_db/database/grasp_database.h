#pragma once
// The grasp database of one object (BADGr after Huebner, with the paper's
// GraspIt!-style checks): sample the mesh, decompose it into boxes, generate
// WSG 50 hypotheses on the exposed box faces, drop those too wide for the
// stroke or colliding (FCL plus an inside test; the one-fingertip shift rule
// rescues one-sided collisions, rim hypotheses back off until free; with
// on_support the table under the object is an obstacle too), close the fingers of the rest to find
// the contacts, test force closure and score robustness. Deterministic for a seed.

#include <cstdint>
#include <functional>
#include <string>

#include "grasp_db/badgr/box_decomposition.h"
#include "grasp_db/hypotheses/grasp_hypothesis.h"
#include "grasp_db/hypotheses/hypothesis_check.h"
#include "grasp_db/quality/grasp_quality.h"
#include "runtime/grasp/grasp_set.h"
#include "runtime/grasp/wsg50_geometry.h"

namespace kg {

struct GraspDatabaseOptions {
  BoxDecompositionOptions boxes;     // BADGr: 3000 samples, gain 0.99, > 4 points per side
  HypothesisOptions hypotheses;      // 5 mm clearance, depths 5/15/30 mm, 3 offsets, 15/40 mm
                                     // rims, upright and tilted +-0.3/0.45/0.6 rad
  HypothesisCheckOptions check;      // 60 mm standoff, shift rule on in 2 mm steps, rims
                                     // back off up to 20 mm in 1 mm steps
  GraspQualityOptions quality;       // mu = 0.5, 16 noise poses of 3 mm / 0.05 rad
  Wsg50Geometry gripper;             // datasheet values and stated assumptions
  bool on_support = true;            // the object stands on its base, the plane z_O = lowest mesh
                                     // vertex (a table): no gripper part may reach below it
  double support_clearance = 0.006;  // metres every gripper part keeps above that plane
  double max_contact_angle = 1.05;   // radians (60 deg): a grasp is dropped when a pad's contact
                                     // normal is further than this from the squeeze axis (that pad
                                     // slides off at any friction below tan 60 deg = 1.7)
  std::uint32_t seed = 1;            // surface sampling and pose noise

  bool IsValid(std::string* error) const;
  // The options as a JSON object (for a bundle's build_params).
  std::string ToJson() const;
};

struct GraspDatabaseSummary {
  int triangles = 0;
  int boxes = 0;
  int hypotheses = 0;     // generated
  int too_wide = 0;       // dropped: opening beyond the stroke
  int palm_collides = 0;  // dropped
  int both_fingers = 0;   // dropped: both fingers collide
  int one_finger = 0;     // dropped: one finger collides and no shift frees it
  int shifted = 0;        // rescued by the shift rule (counted in kept)
  int retreated = 0;      // rim hypotheses rescued by backing off (counted in kept)
  int duplicates = 0;     // dropped: the same pose and opening as a grasp already kept
  int no_contact = 0;     // dropped: a pad closes on nothing
  int steep_contact = 0;  // dropped: a contact normal beyond max_contact_angle of the squeeze axis
  int kept = 0;           // grasps in the set
  int force_closure = 0;  // kept grasps whose nominal contacts pass the antipodal test
  long long placements = 0;  // gripper placements checked with FCL (palm + 2 fingers each)
  double decompose_s = 0;    // sampling and box decomposition
  double bvh_s = 0;          // FCL and Embree hierarchies
  double check_s = 0;        // hypothesis checks (FCL, inside test, shift rule)
  double quality_s = 0;      // contacts, antipodal test, robust score
  double total_s = 0;

  double hypotheses_per_s() const { return check_s > 0 ? hypotheses / check_s : 0.0; }
  double force_closure_fraction() const {
    return kept > 0 ? static_cast<double>(force_closure) / kept : 0.0;
  }
  // A few lines: counts per stage and timings.
  std::string BriefReport() const;
};

struct GraspDatabase {
  GraspSet grasps;                 // sorted by score, best first
  BoxDecomposition decomposition;  // boxes (the set's boxes) and the samples
  GraspDatabaseSummary summary;
};

// Called at the start of each stage ("decompose", "hierarchies", "check",
// "quality") and along the check and quality loops, with the stage's
// completed fraction in [0, 1].
using GraspDatabaseProgress = std::function<void(const std::string& stage, double fraction)>;

// Throws kg::InputError naming `name` for a mesh CheckGraspMesh rejects and
// kg::ArgumentError for invalid options.
GraspDatabase BuildGraspDatabase(const TriangleMesh& mesh_O, const std::string& name,
                                 const GraspDatabaseOptions& options,
                                 const GraspDatabaseProgress& progress = {});

}  // namespace kg
