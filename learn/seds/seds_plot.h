#pragma once
// Pictures of a learned SEDS model with its demonstrations over it:
//   D = 2   streamlines of f from seeds over the plot box, demos on top;
//   D = 1   xdot = f(x) against the demos' (x, xdot) samples;
//   D >= 3  rollouts from the demo starts against the demos, (x1, x2) plane.

#include <string>
#include <vector>

#include "learn/demos_io/demo_set.h"
#include "runtime/dynamics/seds_ds.h"
#include "viz/figure.h"

namespace kg {

struct SedsPlotOptions {
  int seeds_per_side = 14;   // D = 2: streamline seeds on a seeds x seeds grid
  double margin = 0.15;      // plot box = data box grown by this fraction per side
  double stream_time = 0.0;  // s per streamline; 0: 3x the longest demo
  std::string title;         // panel title
};

// Draws into `panel`. demos: positions in the model frame.
void PlotSedsModel(viz::Panel& panel, const SedsDs& ds, const std::vector<Demo>& demos,
                   const SedsPlotOptions& options);

// PlotSedsModel in the one panel of an 800 x 700 figure.
viz::Figure SedsModelFigure(const SedsDs& ds, const std::vector<Demo>& demos,
                            const SedsPlotOptions& options);

}  // namespace kg
