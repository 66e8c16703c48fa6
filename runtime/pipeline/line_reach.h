#pragma once
// The baseline reach: a saturated linear dynamical system to the pre-grasp
// point (0, 0, -standoff) in G, then a straight line along +z_G to the grasp
// centre at approach_speed. The orientation is slerped from the start to the
// grasp's, coupled to the progress towards the pre-grasp point, and is the
// grasp's on the final line.

#include <string>

#include "runtime/pipeline/reach_generator.h"

namespace kg {

struct LineReachOptions {
  double gain = 2.0;               // 1/s of the linear system towards the pre-grasp point
  double max_speed = 0.25;         // m/s cap of the tool speed
  double approach_speed = 0.05;    // m/s along the approach axis
  double switch_distance = 0.003;  // m from the pre-grasp point where the straight approach begins

  bool IsValid(std::string* error) const;
};

class LineReach : public ReachGenerator {
 public:
  explicit LineReach(LineReachOptions options = {});
  const char* name() const override { return "line"; }
  void Start(const ObjectModel& object, const Pose& X_GT, double standoff) override;
  Pose Next(const Pose& X_GT, double dt) override;

 private:
  LineReachOptions options_;
  Eigen::Quaterniond start_rotation_ = Eigen::Quaterniond::Identity();
  double start_distance_ = 0.0;  // m from the start to the pre-grasp point
  double standoff_ = 0.0;
  bool on_line_ = false;  // the straight approach has begun
};

}  // namespace kg
