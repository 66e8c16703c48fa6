#include "learn/seds/ds_projection_plot.h"

#include <algorithm>
#include <cmath>

#include "runtime/common/error.h"

namespace kg {
namespace {

std::vector<double> Row(const Eigen::MatrixXd& m, int r) {
  std::vector<double> v(m.cols());
  for (int i = 0; i < m.cols(); ++i) v[i] = m(r, i);
  return v;
}

}  // namespace

viz::Figure ProjectionFigure(const VectorField& f, const std::vector<Demo>& demos,
                             const std::vector<Eigen::MatrixXd>& rollouts,
                             const ProjectionPlotOptions& options) {
  KG_CHECK_ARG(!demos.empty() || !rollouts.empty(), "no demos or rollouts to draw");
  const int D = static_cast<int>(demos.empty() ? rollouts.front().rows() : demos.front().x.rows());
  KG_CHECK_ARG(D >= 2, "projections need a dimension >= 2, got ", D);
  KG_CHECK_ARG(!demos.empty() || options.stream_time > 0,
               "without demos the streamline time must be given");
  Eigen::VectorXd lo = Eigen::VectorXd::Zero(D), hi = lo, mean = lo;
  double longest = 0;
  int n = 0;
  auto include = [&](const Eigen::MatrixXd& x) {
    KG_CHECK_ARG(x.rows() == D, "a curve has dimension ", x.rows(), ", expected ", D);
    if (x.cols() == 0) return;
    lo = lo.cwiseMin(x.rowwise().minCoeff());
    hi = hi.cwiseMax(x.rowwise().maxCoeff());
    mean += x.rowwise().sum();
    n += static_cast<int>(x.cols());
  };
  for (const Demo& d : demos) {
    include(d.x);
    longest = std::max(longest, d.t(d.t.size() - 1) - d.t(0));
  }
  if (demos.empty()) {
    for (const auto& r : rollouts) include(r);
  }
  KG_CHECK_ARG(n > 0, "nothing to draw");
  mean /= n;
  const Eigen::VectorXd pad = (options.margin * (hi - lo)).cwiseMax(0.05 * (hi - lo).maxCoeff());
  lo -= pad;
  hi += pad;
  auto name = [&](int i) {
    if (i < static_cast<int>(options.names.size())) return options.names[i];
    if (D <= 3) return std::string(1, "xyz"[i]);
    return "x" + std::to_string(i + 1);
  };
  std::vector<std::pair<int, int>> planes = {{0, 1}};
  if (D >= 3) planes = {{0, 1}, {0, 2}, {1, 2}};
  viz::Figure figure(static_cast<int>(planes.size()) * 560, 560, 1,
                     static_cast<int>(planes.size()));
  if (!options.title.empty()) figure.SetTitle(options.title);
  const double T = options.stream_time > 0 ? options.stream_time : 2.0 * std::max(longest, 1e-3);
  const double dt = T / 300.0;
  const double stop = 1e-3 * (hi - lo).norm();
  for (size_t p = 0; p < planes.size(); ++p) {
    const auto [a, b] = planes[p];
    viz::Panel& panel = figure.panel(0, static_cast<int>(p));
    panel.SetEqualAspect(true);
    panel.SetLimits(lo(a), hi(a), lo(b), hi(b));
    const int s = std::max(2, options.seeds_per_side);
    bool labelled = false;
    for (int i = 0; i < s; ++i) {
      for (int j = 0; j < s; ++j) {
        Eigen::VectorXd x = mean;
        x(a) = lo(a) + (hi(a) - lo(a)) * (i + 0.5) / s;
        x(b) = lo(b) + (hi(b) - lo(b)) * (j + 0.5) / s;
        std::vector<double> xs{x(a)}, ys{x(b)};
        for (int k = 0; k < 300; ++k) {
          const Eigen::VectorXd v = f(x);
          if (!v.allFinite()) break;
          x(a) += dt * v(a);
          x(b) += dt * v(b);
          xs.push_back(x(a));
          ys.push_back(x(b));
          if (std::hypot(v(a), v(b)) * dt < 1e-2 * stop) break;  // at rest in the plane
        }
        panel.Line(xs, ys, viz::Color{0.62, 0.7, 0.88, 1}, 0.8,
                   labelled ? "" : "streamlines (slice through the demos)");
        labelled = true;
      }
    }
    for (size_t m = 0; m < demos.size(); ++m) {
      panel.Line(Row(demos[m].x, a), Row(demos[m].x, b), viz::kBlack, 1.6,
                 m == 0 ? "demonstrations" : "");
    }
    for (size_t m = 0; m < rollouts.size(); ++m) {
      if (rollouts[m].cols() == 0) continue;
      panel.Line(Row(rollouts[m], a), Row(rollouts[m], b), viz::Palette(1), 1.4,
                 m == 0 ? (demos.empty() ? "rollout" : "rollouts from the demo starts") : "");
    }
    panel.Scatter({0.0}, {0.0}, viz::Palette(3), 4.0, "attractor");
    panel.SetLabels(name(a) + " (" + options.units + ")", name(b) + " (" + options.units + ")");
    panel.SetTitle(name(a) + "-" + name(b) + " projection");
  }
  return figure;
}

}  // namespace kg
