#include "learn/cds/cds_plot.h"

namespace kg {
namespace {

void Draw(viz::Panel& panel, const Eigen::MatrixXd& x, int mode, viz::Color c, double width,
          const std::string& label) {
  std::vector<double> u(x.cols()), v(x.cols());
  for (int i = 0; i < x.cols(); ++i) {
    u[i] = mode == 3 ? x.col(i).head<2>().norm() : x(mode == 2 ? 0 : mode, i);
    v[i] = mode == 2 ? x(1, i) : x(2, i);
  }
  panel.Line(u, v, c, width, label);
}

}  // namespace

viz::Figure CdsReachFigure(const std::vector<Demo>& demos,
                           const std::vector<Eigen::MatrixXd>& rollouts, const std::string& title) {
  viz::Figure figure(1000, 900, 2, 2);
  figure.SetTitle(title);
  const char* titles[4] = {"x-z", "y-z", "x-y", "approach xi_A vs |xi_T|"};
  const char* xl[4] = {"x (m)", "y (m)", "x (m)", "|xi_T| (m)"};
  const char* yl[4] = {"z (m)", "z (m)", "y (m)", "xi_A = z (m)"};
  for (int mode = 0; mode < 4; ++mode) {
    viz::Panel& p = figure.panel(mode / 2, mode % 2);
    p.SetTitle(titles[mode]);
    p.SetLabels(xl[mode], yl[mode]);
    p.SetEqualAspect(true);
    for (std::size_t d = 0; d < demos.size(); ++d) {
      Draw(p, demos[d].x, mode, viz::kGrey, 1.0, d == 0 ? "demos" : "");
    }
    for (std::size_t r = 0; r < rollouts.size(); ++r) {
      Draw(p, rollouts[r], mode, viz::Palette(static_cast<int>(r)), 1.5,
           r == 0 ? "CDS rollouts" : "");
    }
    p.Scatter({0.0}, {0.0}, viz::kBlack, 4.0, mode == 0 ? "grasp point" : "");
  }
  return figure;
}

viz::Figure CdsDemoRolloutFigure(const CdsController& controller, const std::vector<Demo>& demos,
                                 const std::string& title) {
  std::vector<Eigen::MatrixXd> rollouts;
  for (const Demo& d : demos) {
    rollouts.push_back(
        RolloutCds(controller, d.x.col(0), Eigen::Quaterniond::Identity(), {}).positions);
  }
  return CdsReachFigure(demos, rollouts, title);
}

}  // namespace kg
