#pragma once
// Pictures of one simulated grasping episode (`kgrasp run --png`): the
// camera's depth view with the detections and the selected grasp, and the
// tool's trajectory against the reach generator's reference.

#include "runtime/pipeline/model_library.h"
#include "sim/episode/sim_episode.h"
#include "sim/scene/scene.h"
#include "viz/figure.h"

namespace kg {

// A 900 x 700 picture of the depth image the pipeline saw (captured again
// with options.camera from `scene`, so the same frame for the same seed),
// with every detection's model points (library[detection.model]) and the
// selected grasp centre projected onto it.
viz::Figure EpisodeCameraFigure(const Scene& scene, const SimEpisodeOptions& options,
                                const ModelLibrary& library, const SimEpisodeResult& result);

// A 1200 x 500 picture of the tool path: top view (x, y in W) and height
// over time, measured against reference.
viz::Figure EpisodeTrajectoryFigure(const SimEpisodeResult& result);

}  // namespace kg
