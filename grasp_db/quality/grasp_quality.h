#pragma once
// Quality of a collision-free grasp: close the fingers (ray casts along the
// closing axis), test the contacts for force closure, and score the grasp's
// robustness: the mean antipodal quality (antipodal_test.h) over the nominal
// pose and `noise_samples` poses perturbed by Gaussian position and rotation
// noise, each closing its fingers anew (a pose that closes on nothing scores
// 0). The score is in [0, 1]; it is high when the grasp stays antipodal under
// the pose errors a detector and an arm make.

#include <optional>
#include <random>
#include <string>

#include "grasp_db/hypotheses/finger_closing.h"
#include "grasp_db/quality/antipodal_test.h"

namespace kg {

struct GraspQualityOptions {
  double friction = 0.5;          // Coulomb coefficient mu of the antipodal test
  int noise_samples = 16;         // perturbed poses per grasp
  double sigma_position = 0.003;  // metres, std dev of the position noise along each axis
  double sigma_angle = 0.05;      // radians, std dev of the rotation angle (random axis)
  PadRays pad;                    // rays per pad when closing

  bool IsValid(std::string* error) const;
};

struct GraspQuality {
  std::optional<ContactPair> contacts;  // nominal contacts; nullopt when a pad closes on nothing
  AntipodalTest nominal;                // test of the nominal contacts
  double score = 0.0;                   // robust antipodal quality in [0, 1]
};

// Draws the pose noise from `rng`. Throws kg::ArgumentError for invalid options.
GraspQuality EvaluateGrasp(const ObjectRayCaster& rays, const Wsg50Geometry& gripper,
                           const Pose& X_OG, double opening, const GraspQualityOptions& options,
                           std::mt19937& rng);

// What `score` measures, in one line (stored with the grasp set).
std::string ScoreDescription(const GraspQualityOptions& options);

}  // namespace kg
