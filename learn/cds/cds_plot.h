#pragma once
// Pictures of CDS reaches in the grasp frame G: demonstrations (grey) and
// rollouts (colours) in four panels: x-z, y-z and x-y projections (m), and
// xi_A = z against |xi_T| = |(x, y)| (m), the plane of the inference model.

#include <string>
#include <vector>

#include "learn/demos_io/demo_set.h"
#include "runtime/dynamics/cds_controller.h"
#include "viz/figure.h"

namespace kg {

// A 1000 x 900 figure of 2 x 2 panels. demos: 3-D positions in G;
// rollouts: (3 x N) positions in G.
viz::Figure CdsReachFigure(const std::vector<Demo>& demos,
                           const std::vector<Eigen::MatrixXd>& rollouts, const std::string& title);

// CdsReachFigure of `demos` against rollouts of `controller` from each
// demo's first position (identity start orientation, no push).
viz::Figure CdsDemoRolloutFigure(const CdsController& controller, const std::vector<Demo>& demos,
                                 const std::string& title);

}  // namespace kg
