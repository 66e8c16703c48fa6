#include "sim/episode/sim_episode.h"

#include <cmath>

#include "sim/episode/sim_episode_rig.h"

namespace kg {

bool SimEpisodeOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  std::string why;
  if (!world.IsValid(&why)) return fail("world: " + why);
  if (!camera.IsValid(&why)) return fail("camera: " + why);
  if (!(settle_time >= 0.0)) return fail("settle_time must not be negative");
  if (push && (!(push->delay >= 0.0) || !(push->duration >= 0.0) || !std::isfinite(push->force))) {
    return fail("push delay and duration must not be negative, force finite");
  }
  if (!(lifted_fraction > 0.0 && lifted_fraction <= 1.0))
    return fail("lifted_fraction must be in (0, 1]");
  if (!(axis_tolerance > 0.0) || !(translation_tolerance_rel > 0.0) || !(add_tolerance_rel > 0.0) ||
      !(moved_tolerance > 0.0)) {
    return fail("ground-truth tolerances must be positive");
  }
  if (!fault_options.IsValid(&why)) return fail("fault_options: " + why);
  if (!(rest_check_time >= 0.0) || !(rest_speed > 0.0))
    return fail("rest_check_time must not be negative, rest_speed must be positive");
  return true;
}

SimEpisodeResult RunSimEpisode(const Scene& scene, GraspPipeline& pipeline,
                               const SimEpisodeOptions& options, std::mt19937& rng,
                               const StageCallback& on_stage) {
  SimEpisodeRig rig(scene, options, rng);
  EpisodeResult r = pipeline.Run(rig.camera(), rig.arm(), rig.gripper(), rig.clock(), rng,
                                 [&](const StageRecord& s) {
                                   rig.OnStage(s);
                                   if (on_stage) on_stage(s);
                                 });
  return rig.Finish(std::move(r), pipeline.library());
}

}  // namespace kg
