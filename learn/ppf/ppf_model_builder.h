#pragma once
// Offline PPF model building (Drost et al. 2010) with the paper's pruning
// for objects symmetric about z.
//
// Surflets are sampled from the mesh at sampling_step_rel x diameter;
// every ordered pair with a valid key goes into the hash table. In symmetric
// mode, pairs with the same key are compared with the pairs already kept
// under that key: the rigid transform X that aligns a kept pair A with the
// new pair B (X = T_gB^-1 Rx(phi_B - phi_A) T_gA, mapping A's reference
// surflet onto B's and A's target into B's half-plane) is a rotation about
// the object z axis when its translation is below d_th and the roll and
// pitch of its rotation (XYZ Euler; measured as the tilt of X's z axis) are
// below alpha_th. The translation is taken in a frame on the z axis at the
// height of A's reference (X(c) - c, c = (0, 0, z_A)): a rotation about z has
// none wherever the origin sits on the axis, and a near-rotation is not
// penalised for the object's height. Then B is redundant: it is discarded and A's weight grows
// by 1. Before the test every pair is rotated about z so that its reference lies on the x-z
// meridian (for a symmetric object a pair and its z-rotation are interchangeable), and references
// closer than d_th / 2 with normals within alpha_th / 2 share one accumulator row: the kept pairs
// then refer to a few meridian references instead of every surflet, which keeps the accumulator
// small (a few KB) and the vote pose within d_th / 2 of the sampled pair's.

#include <optional>
#include <random>
#include <string>

#include "runtime/geometry/symmetry.h"
#include "runtime/geometry/triangle_mesh.h"
#include "runtime/ppf/ppf_model.h"

namespace kg {

struct PpfBuildOptions {
  std::optional<PpfMode> mode;      // default: symmetric for symmetry z, Drost otherwise
  double sampling_step_rel = 0.05;  // model surflet spacing, x diameter (Drost's tau_d)
  double distance_step_rel = 0.05;  // feature distance bin, x diameter
  int num_angle_bins = 30;          // feature angle bins over [0, pi] (6 degrees)
  int num_alpha_bins = 30;          // alpha bins over a turn (12 degrees)
  double refine_step_rel = 0.015;   // spacing of the ICP / scoring cloud, x diameter
  double normal_angle = 0.52;  // radians: closer surflets with normals this different are both kept
  double d_th_rel = 0.05;      // symmetric pruning: translation threshold, x diameter
  double alpha_th = 0.21;      // symmetric pruning: roll/pitch threshold, radians (12 degrees)
  std::uint32_t seed = 0;      // surface sampling
  bool IsValid(std::string* error) const;
};

struct PpfBuildSummary {
  PpfMode mode = PpfMode::kDrost;
  double diameter = 0;            // metres
  int surflets = 0;               // N
  int rows = 0;                   // accumulator rows (distinct reference surflets kept)
  int keys = 0;                   // distinct keys
  std::int64_t pairs_total = 0;   // ordered pairs with a valid key
  std::int64_t pairs_stored = 0;  // entries
  double discarded_fraction = 0;  // 1 - stored / total
  int refine_surflets = 0;
  double seconds = 0;        // wall-clock build time
  std::string quantisation;  // e.g. "d 6.5 mm (0.05 diam) x 30 angle bins, alpha 30 bins, d_th 6.5
                             // mm, alpha_th 12 deg"
  std::string BriefReport() const;  // one line
};

struct PpfBuildResult {
  PpfModel model;
  PpfBuildSummary summary;
};

// Builds the model of `mesh` (object frame, metres). Throws
// kg::ArgumentError for invalid options, an empty mesh, or symmetric mode
// on an object without symmetry.
PpfBuildResult BuildPpfModel(const TriangleMesh& mesh, Symmetry symmetry, const std::string& name,
                             const PpfBuildOptions& options = {});

// The same from given surflets (object frame), for tests and for callers
// that sample themselves; `refine` is the ICP / scoring cloud.
PpfBuildResult BuildPpfModelFromSurflets(const Surflets& surflets, const Surflets& refine,
                                         double diameter, Symmetry symmetry,
                                         const std::string& name, const PpfBuildOptions& options);

}  // namespace kg
