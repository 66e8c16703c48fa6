#include "learn/bundle_compiler/pieces_figure.h"

#include <algorithm>
#include <array>
#include <utility>
#include <vector>

#include "runtime/common/atomic_file.h"
#include "viz/figure.h"

namespace kg {
namespace {

using Point2 = std::pair<double, double>;

double Cross(const Point2& o, const Point2& a, const Point2& b) {
  return (a.first - o.first) * (b.second - o.second) - (a.second - o.second) * (b.first - o.first);
}

// The 2-D convex hull (Andrew's monotone chain), counter-clockwise.
std::vector<Point2> Hull2(std::vector<Point2> p) {
  std::sort(p.begin(), p.end());
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  std::vector<Point2> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && Cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && Cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

}  // namespace

void DrawPiecesFigure(const CollisionGeometry& geometry, const std::vector<Grasp>& grasps,
                      const std::string& title, const std::filesystem::path& png) {
  struct View {
    int u, v;
    const char* name;
    const char* xlabel;
    const char* ylabel;
  };
  const std::array<View, 3> views = {View{0, 1, "top (x-y)", "x (mm)", "y (mm)"},
                                     View{0, 2, "front (x-z)", "x (mm)", "z (mm)"},
                                     View{1, 2, "side (y-z)", "y (mm)", "z (mm)"}};
  viz::Figure fig(1500, 540, 1, 3);
  fig.SetTitle(title);
  for (int c = 0; c < 3; ++c) {
    const View& view = views[c];
    viz::Panel& panel = fig.panel(0, c);
    panel.SetTitle(view.name);
    panel.SetLabels(view.xlabel, view.ylabel);
    panel.SetEqualAspect(true);
    std::vector<double> x, y;
    const Eigen::Matrix3Xd& V = geometry.mesh.vertices;
    for (Eigen::Index i = 0; i < V.cols(); ++i) {
      x.push_back(1000 * V(view.u, i));
      y.push_back(1000 * V(view.v, i));
    }
    panel.Scatter(x, y, viz::kGrey, 0.8);
    for (size_t k = 0; k < geometry.convex_pieces.size(); ++k) {
      const Eigen::Matrix3Xd& P = geometry.convex_pieces[k].vertices;
      std::vector<Point2> pts;
      for (Eigen::Index i = 0; i < P.cols(); ++i)
        pts.emplace_back(1000 * P(view.u, i), 1000 * P(view.v, i));
      std::vector<double> hx, hy;
      for (const Point2& p : Hull2(pts)) {
        hx.push_back(p.first);
        hy.push_back(p.second);
      }
      if (hx.size() < 3) continue;
      viz::Color fill = viz::Palette(static_cast<int>(k));
      viz::Color stroke = fill;
      fill.a = 0.25;
      panel.Polygon(hx, hy, fill, stroke, 0.6);
    }
    const viz::Color red{0.85, 0.1, 0.1, 1};
    for (size_t k = 0; k < grasps.size(); ++k) {
      const Grasp& g = grasps[k];
      const Eigen::Vector3d p = g.X_OG.translation(), x = g.X_OG.linear().col(0),
                            z = g.X_OG.linear().col(2);
      const Eigen::Vector3d a = 1000 * (p - 0.5 * g.opening * x),
                            b = 1000 * (p + 0.5 * g.opening * x);
      const Eigen::Vector3d from = 1000 * (p - 0.03 * z), centre = 1000 * p;
      panel.Line({a(view.u), b(view.u)}, {a(view.v), b(view.v)}, viz::kBlack, 1.2);
      panel.Scatter({a(view.u), b(view.u)}, {a(view.v), b(view.v)}, viz::kBlack, 2.5,
                    k == 0 && c == 0 ? "best grasps: pads, approach" : "");
      panel.Line({from(view.u), centre(view.u)}, {from(view.v), centre(view.v)}, red, 1.5);
    }
  }
  WriteFileAtomically(png, fig.EncodePng());
}

}  // namespace kg
