#pragma once
// Pictures of CDS reaches in the grasp frame G: demonstrations (grey) and
// rollouts (colours) in four panels: x-z, y-z and x-y projections (m), and
// xi_A = z against |xi_T| = |(x, y)| (m), the plane of the inference model.

#include <string>
#include <vector>

#include "learn/demos_io/demo_set.h"
#include "viz/figure.h"

namespace kg {

// demos: 3-D positions in G; rollouts: (3 x N) positions in G. Draws into a
// figure made with 2 x 2 panels.
void PlotCdsReaches(viz::Figure& figure, const std::vector<Demo>& demos,
                    const std::vector<Eigen::MatrixXd>& rollouts, const std::string& title);

}  // namespace kg
