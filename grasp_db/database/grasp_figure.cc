#include "grasp_db/database/grasp_figure.h"

#include <algorithm>
#include <vector>

#include "runtime/common/atomic_file.h"
#include "viz/figure.h"

namespace kg {
namespace {

// Box edges as pairs of corner indices (corners as in OrientedBox::Corners).
constexpr int kEdges[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                               {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};

struct View {
  int u, v;  // object axes shown horizontally and vertically
  const char* title;
  const char* xlabel;
  const char* ylabel;
};
constexpr View kViews[3] = {{0, 1, "top (x-y)", "x [m]", "y [m]"},
                            {0, 2, "front (x-z)", "x [m]", "z [m]"},
                            {1, 2, "side (y-z)", "y [m]", "z [m]"}};

void DrawBox(viz::Panel& p, const View& view, const OrientedBox& box_O, viz::Color c,
             double width) {
  const Eigen::Matrix<double, 3, 8> corners = box_O.Corners();
  for (const auto& e : kEdges) {
    p.Line({corners(view.u, e[0]), corners(view.u, e[1])},
           {corners(view.v, e[0]), corners(view.v, e[1])}, c, width);
  }
}

}  // namespace

void DrawGraspFigure(const BoxDecomposition& d, const GraspSet& grasps,
                     const Wsg50Geometry& gripper, int top, const std::string& title,
                     const std::filesystem::path& png) {
  viz::Figure fig(1500, 540, 1, 3);
  fig.SetTitle(title);
  const int shown = std::min<int>(top, static_cast<int>(grasps.size()));
  for (int pi = 0; pi < 3; ++pi) {
    const View& view = kViews[pi];
    viz::Panel& p = fig.panel(0, pi);
    p.SetTitle(view.title);
    p.SetLabels(view.xlabel, view.ylabel);
    p.SetEqualAspect(true);
    for (int b = 0; b < static_cast<int>(d.boxes.size()); ++b) {
      std::vector<double> x, y;
      for (Eigen::Index n = 0; n < d.points_O.cols(); ++n) {
        if (d.point_box[n] != b) continue;
        x.push_back(d.points_O(view.u, n));
        y.push_back(d.points_O(view.v, n));
      }
      viz::Color c = viz::Palette(b);
      c.a = 0.35;
      p.Scatter(x, y, c, 1.2, pi == 0 ? "box " + std::to_string(b) : "");
      DrawBox(p, view, d.boxes[b], viz::Palette(b), 1.5);
    }
    for (int g = 0; g < shown; ++g) {
      const Grasp& grasp = grasps[g];
      viz::Color c = g == 0 ? viz::kBlack : viz::kGrey;
      for (Finger f : {Finger::kA, Finger::kB}) {
        DrawBox(p, view, gripper.FingerBox(f, grasp.opening).Transformed(grasp.X_OG), c,
                g == 0 ? 1.6 : 0.8);
      }
      const Eigen::Vector3d from = grasp.X_OP().translation(), to = grasp.X_OG.translation();
      p.Arrows({from[view.u]}, {from[view.v]}, {to[view.u] - from[view.u]},
               {to[view.v] - from[view.v]}, c, 1.0, g == 0 ? 1.6 : 0.8);
      p.Scatter({grasp.contact_a_O[view.u], grasp.contact_b_O[view.u]},
                {grasp.contact_a_O[view.v], grasp.contact_b_O[view.v]},
                viz::Color{0.85, 0.1, 0.1, 1}, 3.0, pi == 0 && g == 0 ? "contacts" : "");
    }
  }
  WriteFileAtomically(png, fig.EncodePng());
}

}  // namespace kg
