#pragma once
// A CDS model (Shukla & Billard 2012): coupled dynamical systems for a
// reach-to-grasp motion in the grasp frame G (origin at the grasp point, the
// gripper approaching from negative z_G along the approach axis z_G):
//   xi_T = (x, y)  tangent coordinates, driven by the master SEDS f_T;
//   xi_A = z       approach coordinate, driven by the slave SEDS f_A;
//   the inference mixture P(Psi(xi_T), xi_A), Psi(xi_T) = |xi_T|, couples
//   them: the slave tracks E[xi_A | Psi(xi_T)] - E[xi_A | Psi(0)].
//
// Bundle section layout (/cds, kCdsSection in runtime/bundle/bundle_sections.h):
//   @kind "cds", @psi "norm", @alpha, @beta, @verified (0: written with
//   --allow-unverified after failing verification; absent in older bundles: 1)
//   master/     SEDS group (dim 2, target 0), m and m/s
//   slave/      SEDS group (dim 1, target 0), m and m/s
//   inference/  priors, means, covariances of the 2-D mixture over (|xi_T|, xi_A), m

#include <string>

#include "runtime/bundle/h5.h"
#include "runtime/dynamics/gaussian_mixture.h"
#include "runtime/dynamics/seds_model.h"

namespace kg {

struct CdsModel {
  SedsModel master;           // dim 2 over xi_T (m), target at the origin
  SedsModel slave;            // dim 1 over xi_A (m), target at the origin
  GaussianMixture inference;  // dim 2 over (|xi_T|, xi_A), m
  double alpha = 1.0;         // slave speed factor (> 0), the learner's default
  double beta = 1.0;          // coupling gain (> 0), the learner's default
  bool verified = true;       // false: failed the learner's verification of the coupled system
};

// Sizes (master 2-D, slave 1-D, inference 2-D), validity of the parts, both
// SEDS targets at the origin, alpha > 0 and beta > 0.
bool IsValid(const CdsModel& model, std::string* error);

// E[xi_A | Psi = psi] of the inference mixture (Gaussian mixture regression), m.
double ConditionalApproach(const GaussianMixture& inference, double psi);

// Writes the layout above into `section`, the (empty) group from
// BundleWriter::CreateSection(kCdsSection). Throws kg::ArgumentError for an
// invalid model.
void WriteCdsModel(h5::Group& section, const CdsModel& model);
// Reads and validates; throws kg::InputError naming the file and group, also
// for a model marked unverified unless require_certified is false (the
// verifier and the evaluation tools).
CdsModel ReadCdsModel(const h5::Group& section, bool require_certified = true);

}  // namespace kg
