#pragma once
// The object frame O of a kitchenware mesh, found from its shape: z along the
// axis of revolution, pointing from the base to the opening, the origin on
// the axis at the lowest point of the object (where it rests on a table).
//
// 1. Candidate axes: the three principal axes of the surface's second moments
//    (or the given up direction).
// 2. Each candidate is refined by a robust fit of the axis of revolution to
//    surflets: on a surface of revolution every normal line meets the axis,
//    so det[p - c, a, n] = 0 (alternating least squares for the direction a
//    and the point c, Tukey weights; a handle or a scan's noise is
//    down-weighted, not fitted).
// 3. Rotational symmetry about the fitted axis: the surface turned by 7
//    angles about it must land on itself. The candidate whose turned samples
//    miss the surface by more than the tolerance least often wins; the
//    fraction that misses by more than symmetry_decision_factor x the
//    tolerance decides. A scan's noise, a slightly oval rim or a small axis
//    error move the turned surface by about the tolerance (2.9 % of the YCB
//    cup's turned samples miss by more than 2.5 mm), a handle or a spout by
//    centimetres: the wide count keeps the two apart by a margin, where one
//    threshold near the noise would flip between two scans of one cup.
// 4. Which end is up: the opening of a cup, bowl, glass or plate faces up: the
//    end whose surface near the axis lies deeper inside the object's extent.
//    When both ends are closed (a can) the file's own direction is kept and
//    the choice is reported as ambiguous.
// 5. x of O: the file axis least aligned with z, projected (deterministic).

#include <Eigen/Core>
#include <optional>
#include <string>

#include "runtime/geometry/pose.h"
#include "runtime/geometry/symmetry.h"
#include "runtime/geometry/triangle_mesh.h"

namespace kg {

struct ObjectFrameOptions {
  std::optional<Eigen::Vector3d> up_F;  // unit, file frame; empty: found (auto)
  std::optional<Symmetry> symmetry;     // empty: detected (auto)
  int fit_samples = 4000;               // surflets of the axis fit and the symmetry queries
  int target_samples = 40000;           // surface samples the turned queries are compared with
  double symmetry_tolerance_rel =
      0.015;  // x diagonal: a turned sample this close lands on the surface
  double symmetry_tolerance_min = 0.0025;  // metres: never tighter (a scan's noise and roundness)
  double symmetry_max_outliers = 0.03;     // symmetric when fewer turned samples miss the
                                           // surface by more than the wide tolerance:
  double symmetry_decision_factor = 2.0;   // x the tolerance
  double ambiguous_depth_rel = 0.05;       // x height: ends whose depths differ less are alike
  std::uint32_t seed = 1;                  // surface sampling
  bool IsValid(std::string* error) const;
};

struct ObjectFrameResult {
  Pose X_OF;                      // the file frame F in the object frame O (p_O = X_OF * p_F)
  Eigen::Vector3d axis_F;         // unit, file frame: z of O
  Eigen::Vector3d origin_F;       // metres, file frame: origin of O (on the axis, at the bottom)
  double axis_offset = 0;         // metres: distance of the axis from the file origin
  double fit_residual = 0;        // metres: RMS of the fit's residual over its inliers
  double fit_inliers = 0;         // fraction of the surflets the fit kept
  double symmetry_outliers = 0;   // fraction of turned samples farther than the tolerance
  double symmetry_tolerance = 0;  // metres
  double symmetry_outliers_wide = 0;    // fraction farther than the wide tolerance (decides)
  double symmetry_tolerance_wide = 0;   // metres, symmetry_decision_factor x the tolerance
  bool symmetric = false;               // detected (symmetry_outliers_wide < symmetry_max_outliers)
  Symmetry symmetry = Symmetry::kNone;  // the one to use: given, or detected
  bool symmetry_given = false;
  bool up_given = false;
  bool up_ambiguous = false;  // both ends alike: the file's direction was kept
  double depth_top = 0,
         depth_bottom = 0;  // metres: how deep the surface at the axis lies from each end
  double height = 0;        // metres: extent along z of O
  double diameter = 0;      // metres: largest extent across z
  double seconds = 0;

  // A few lines: the axis, its fit, the symmetry decision, the up choice and the centring.
  std::string BriefReport() const;
};

// Finds O for `mesh` (metres, file frame; closed). Throws kg::ArgumentError
// for invalid options or an empty mesh.
ObjectFrameResult FindObjectFrame(const TriangleMesh& mesh, const ObjectFrameOptions& options = {});

}  // namespace kg
