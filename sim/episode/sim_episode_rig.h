#pragma once
// The simulated hardware of one episode and its ground truth, apart from who
// runs the pipeline: RunSimEpisode drives it in-process, the ROS
// sim_hardware node (ros/) drives it over topics. It builds the scene's
// MuJoCo world, lets it settle, puts the simulated Xtion (objects where
// physics holds them), the fault injector and the clock behind the hardware
// interfaces, records where the objects are as each pipeline state ends, and
// judges the pipeline's result against physics (the rules of
// sim_episode.h).
//
//   SimEpisodeRig rig(scene, options, rng);
//   EpisodeResult r = pipeline.Run(rig.camera(), rig.arm(), rig.gripper(), rig.clock(), rng,
//                                  [&](const StageRecord& s) { rig.OnStage(s); });
//   SimEpisodeResult out = rig.Finish(std::move(r), pipeline.library());

#include <chrono>
#include <memory>
#include <random>
#include <vector>

#include "runtime/pipeline/model_library.h"
#include "sim/episode/fault_injector.h"
#include "sim/episode/live_camera.h"
#include "sim/episode/sim_clock.h"
#include "sim/episode/sim_episode.h"

namespace kg {

class SimEpisodeRig {
 public:
  // `scene` must have its objects' geometry loaded. `rng` (kept by
  // reference: it must outlive the rig) feeds the push direction. Throws
  // kg::ArgumentError for invalid options.
  SimEpisodeRig(const Scene& scene, const SimEpisodeOptions& options, std::mt19937& rng);
  SimEpisodeRig(const SimEpisodeRig&) = delete;
  SimEpisodeRig& operator=(const SimEpisodeRig&) = delete;

  Camera& camera() { return camera_; }
  Arm& arm() { return world_.arm(); }
  Gripper& gripper() { return world_.gripper(); }
  SimClock& clock() { return clock_; }
  SimWorld& world() { return world_; }

  // Called as each pipeline state ends: the fault injector's hook, the push
  // scheduled when the first selection succeeds, the objects' poses noted.
  void OnStage(const StageRecord& stage);

  // The ground truth over the pipeline's verdict `r`, then the rest check
  // (the arm left rest_check_time under its last command). Reads of `r`:
  // success, cause, detail, target, perception.detections[target] (object,
  // model, X_WO), perception_stage and grasp (X_WG, lift_height). Call once.
  SimEpisodeResult Finish(EpisodeResult r, const ModelLibrary& library);

 private:
  // Steps the world for the settle time; the scene with the objects where
  // they came to rest (also into X_WO_start_).
  Scene Settle();

  Scene scene_;
  SimEpisodeOptions options_;
  std::mt19937& rng_;
  std::chrono::steady_clock::time_point wall0_;
  SimWorld world_;
  std::vector<Pose> X_WO_start_;
  SimCamera sim_camera_;
  FaultInjector injector_;
  LiveCamera camera_;
  SimClock clock_;
  double t_start_ = 0.0;
  std::vector<std::vector<Pose>> X_WO_stage_;  // the objects where each stage ended
  std::vector<Pose> X_WO_close_;               // where the last reach ended
  bool push_scheduled_ = false;
};

}  // namespace kg
