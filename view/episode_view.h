#pragma once
// The 3-D page of one simulated grasping episode (`kgrasp run --html F`):
// the table and the objects at their true poses, what the pipeline detected
// (each model's mesh at the detected pose, with its name and score), the
// tool's path against the reach generator's reference, the chosen grasp
// (the WSG 50 at the grasp pose, the pre-grasp and lift poses), and the
// stages on a time line. World frame W, metres, z up.

#include <string>

#include "runtime/pipeline/model_library.h"
#include "sim/episode/sim_episode.h"
#include "sim/scene/scene.h"
#include "view/view_page.h"

namespace kg::view {

// `library` is the pipeline's (detections index it); `title` heads the page.
ViewPage ViewEpisode(const Scene& scene, const ModelLibrary& library,
                     const SimEpisodeResult& result, const std::string& title);

}  // namespace kg::view
