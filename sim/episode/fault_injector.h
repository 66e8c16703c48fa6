#pragma once
// Injects faults (FaultKind) into the simulated hardware of one episode. It
// acts only on the simulation (the camera's frames, the world's objects,
// the simulated arm's command interface, the simulated gripper's force);
// the pipeline sees what real hardware would show.
//
//   dropped_frame      the first frame is empty (0 points)
//   nan_frame          the first frame has every pixel NaN
//   half_frame         the first frame has its upper or lower half of rows NaN
//   object_pushed      push_delay after the reach begins, the object slides
//                      push_distance across the table (teleported, at rest)
//   closed_on_nothing  when the fingers are told to close, the object is
//                      moved out from between them: along the closing axis
//                      (or across it for a grasp that closes vertically),
//                      by its diameter plus miss_clearance, towards the
//                      point below the arm's home tool position
//   lift_slip          once the tool has risen slip_rise after the close
//                      command, the grip force drops to slip_force until the
//                      next gripper command: the object slides out
//   command_refused    refusal_delay after the reach begins, the arm refuses
//                      commands for refusal_duration
//
// Distances, delays and durations are drawn uniformly from their ranges
// with the injector's own seed (the pipeline's random stream is untouched).

#include <random>
#include <string>
#include <vector>

#include "runtime/geometry/point_cloud.h"
#include "runtime/pipeline/episode_result.h"
#include "sim/episode/fault_kind.h"
#include "sim/physics/sim_world.h"

namespace kg {

struct FaultOptions {
  double push_distance_min = 0.03, push_distance_max = 0.05;  // m
  double push_delay_min = 0.2, push_delay_max = 0.6;          // s after the reach begins
  double miss_clearance = 0.06;  // m beyond the object's diameter (closed_on_nothing)
  double slip_force = 0.5;       // N the grip weakens to
  double slip_rise_min = 0.03, slip_rise_max = 0.07;               // m the tool has risen
  double refusal_delay_min = 0.1, refusal_delay_max = 1.0;         // s after the reach begins
  double refusal_duration_min = 0.02, refusal_duration_max = 0.3;  // s

  bool IsValid(std::string* error) const;
};

class FaultInjector {
 public:
  // `object`: the scene object the faults act on (the episode's target).
  // Throws kg::ArgumentError for invalid options or an object index out of
  // range.
  FaultInjector(SimWorld& world, int object, std::vector<FaultKind> faults,
                const FaultOptions& options, unsigned seed);

  // The camera's frame filter (LiveCamera): corrupts the first frame when a
  // frame fault is planned.
  void OnFrame(PointCloud& cloud_C);
  // The pipeline's stage callback: the reach begins when selection succeeds.
  void OnStage(const StageRecord& stage);
  // After every physics step (SimClock's step hook).
  void OnStep();

  const std::vector<FaultKind>& planned() const { return planned_; }
  // The planned faults that took effect (a fault planned for the lift does
  // not happen in an episode that never lifts).
  std::vector<FaultKind> fired() const;
  // One line per fault that took effect: what was done.
  const std::vector<std::string>& log() const { return log_; }

 private:
  bool Planned(FaultKind k) const;
  void Fire(FaultKind k, const std::string& what);
  double Uniform(double lo, double hi);

  SimWorld& world_;
  int object_;
  std::vector<FaultKind> planned_;
  FaultOptions options_;
  std::mt19937 rng_;
  std::vector<FaultKind> fired_;
  std::vector<std::string> log_;
  int frames_ = 0;
  double t_reach_ = -1.0;    // world time the reach began (< 0: not yet)
  double push_at_ = -1.0;    // world time of the push
  bool close_seen_ = false;  // the fingers were told to close
  double close_z_ = 0.0;     // m, tool z at that moment
  double slip_rise_ = 0.0;
  bool refusal_scheduled_ = false;
};

}  // namespace kg
