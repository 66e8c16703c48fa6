#pragma once
// Pictures of a learned dynamical system of dimension >= 2 against
// demonstrations: one panel per coordinate plane (x-y, x-z, y-z for 3-D; one
// panel for 2-D), each with the streamlines of the field on the slice through
// the demos (the other coordinates held at the demos' mean, the field's
// in-plane part integrated), the demonstrations (black) and the rollouts
// from their starts (coloured), a legend, and axes labelled with their units.

#include <string>
#include <vector>

#include "learn/demos_io/demo_set.h"
#include "learn/seds/ds_evaluation.h"
#include "viz/figure.h"

namespace kg {

struct ProjectionPlotOptions {
  std::string title;
  std::string units = "m";         // axis unit label
  std::vector<std::string> names;  // coordinate names; empty: x, y, z (x1.. beyond 3)
  int seeds_per_side = 10;         // streamline seeds per panel side
  double margin = 0.15;            // plot box = data box grown by this fraction per side
  double stream_time = 0;          // s per streamline; 0: 2x the longest demo
};

// demos: positions in the model frame; rollouts: (D x N) each. Either may be
// empty (without demos, stream_time must be > 0). Throws kg::ArgumentError
// for nothing to draw or a dimension below 2.
viz::Figure ProjectionFigure(const VectorField& f, const std::vector<Demo>& demos,
                             const std::vector<Eigen::MatrixXd>& rollouts,
                             const ProjectionPlotOptions& options);

}  // namespace kg
