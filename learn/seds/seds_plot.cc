#include "learn/seds/seds_plot.h"

#include <algorithm>
#include <cmath>

#include "runtime/common/error.h"
#include "runtime/dynamics/ds_rollout.h"

namespace kg {
namespace {

// Row r of m as a std::vector (the plotting API's input).
std::vector<double> Row(const Eigen::MatrixXd& m, int r) {
  std::vector<double> v(m.cols());
  for (int i = 0; i < m.cols(); ++i) v[i] = m(r, i);
  return v;
}

}  // namespace

void PlotSedsModel(viz::Panel& panel, const SedsDs& ds, const std::vector<Demo>& demos,
                   const SedsPlotOptions& options) {
  KG_CHECK_ARG(!demos.empty(), "no demos to draw");
  const int D = ds.dim();
  Eigen::VectorXd lo = ds.model().target, hi = ds.model().target;
  double longest = 0;
  for (const auto& d : demos) {
    KG_CHECK_ARG(d.x.rows() == D, "demo ", d.id, " has dimension ", d.x.rows(), ", model ", D);
    lo = lo.cwiseMin(d.x.rowwise().minCoeff());
    hi = hi.cwiseMax(d.x.rowwise().maxCoeff());
    longest = std::max(longest, d.t(d.t.size() - 1) - d.t(0));
  }
  const Eigen::VectorXd pad =
      (options.margin * (hi - lo)).cwiseMax(1e-9 + 0.05 * (hi - lo).maxCoeff());
  lo -= pad;
  hi += pad;
  if (!options.title.empty()) panel.SetTitle(options.title);
  const viz::Color demo_colour = viz::kBlack;
  if (D == 1) {
    std::vector<double> xs, fs;
    Eigen::VectorXd x(1), f(1);
    for (int i = 0; i <= 200; ++i) {
      x(0) = lo(0) + (hi(0) - lo(0)) * i / 200.0;
      ds.Velocity(x.data(), f.data());
      xs.push_back(x(0));
      fs.push_back(f(0));
    }
    for (const auto& d : demos) panel.Scatter(Row(d.x, 0), Row(d.xdot, 0), viz::kGrey, 1.5);
    panel.Line(xs, fs, viz::Palette(0), 2.0, "f(x)");
    panel.SetLabels("x", "xdot");
    return;
  }
  panel.SetEqualAspect(true);
  panel.SetLimits(lo(0), hi(0), lo(1), hi(1));
  RolloutOptions ro;
  ro.dt = std::max(longest, 1e-3) / 400.0;
  ro.max_time = options.stream_time > 0 ? options.stream_time : 3.0 * std::max(longest, 1e-3);
  ro.tolerance = 1e-3 * (hi - lo).maxCoeff();
  ro.record_every = 2;
  if (D == 2) {
    const int n = std::max(2, options.seeds_per_side);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        Eigen::VectorXd x0(2);
        x0 << lo(0) + (hi(0) - lo(0)) * (i + 0.5) / n, lo(1) + (hi(1) - lo(1)) * (j + 0.5) / n;
        const Rollout r = RolloutDs(ds, x0, ro);
        panel.Line(Row(r.positions, 0), Row(r.positions, 1), viz::Color{0.55, 0.65, 0.85, 1}, 0.8);
      }
    }
    for (const auto& d : demos) panel.Line(Row(d.x, 0), Row(d.x, 1), demo_colour, 1.6);
  } else {
    for (size_t i = 0; i < demos.size(); ++i) {
      const auto& d = demos[i];
      panel.Line(Row(d.x, 0), Row(d.x, 1), demo_colour, 1.6);
      const Rollout r = RolloutDs(ds, d.x.col(0), ro);
      panel.Line(Row(r.positions, 0), Row(r.positions, 1), viz::Palette(static_cast<int>(i)), 1.2);
    }
  }
  panel.Scatter({ds.model().target(0)}, {ds.model().target(1)}, viz::Palette(3), 4.0);
  panel.SetLabels("x1", "x2");
}

viz::Figure SedsModelFigure(const SedsDs& ds, const std::vector<Demo>& demos,
                            const SedsPlotOptions& options) {
  viz::Figure figure(800, 700);
  PlotSedsModel(figure.panel(), ds, demos, options);
  return figure;
}

}  // namespace kg
