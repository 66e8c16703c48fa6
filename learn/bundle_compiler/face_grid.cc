#include "learn/bundle_compiler/face_grid.h"

#include <algorithm>
#include <cmath>

#include "runtime/common/error.h"

namespace kg {

void VisitTriangleGrid(const Eigen::Vector3d& a_in, const Eigen::Vector3d& b_in,
                       const Eigen::Vector3d& c_in, double spacing,
                       const std::function<void(const Eigen::Vector3d&)>& visit) {
  // a -> b the longest edge, c the apex.
  Eigen::Vector3d a = a_in, b = b_in, c = c_in;
  if ((c - a).squaredNorm() > (b - a).squaredNorm()) std::swap(b, c);
  if ((c - b).squaredNorm() > (b - a).squaredNorm()) std::swap(a, c);
  const double base = (b - a).norm();
  const double height = base > 0 ? (b - a).cross(c - a).norm() / base : 0.0;
  const int rows = std::max(1, static_cast<int>(std::ceil(height / spacing)));
  for (int r = 0; r <= rows; ++r) {
    const double t = static_cast<double>(r) / rows;
    const Eigen::Vector3d from = a + t * (c - a), to = b + t * (c - b);
    const int steps = static_cast<int>(std::ceil((to - from).norm() / spacing));
    for (int k = 0; k <= steps; ++k)
      visit(steps > 0 ? Eigen::Vector3d(from + (static_cast<double>(k) / steps) * (to - from))
                      : from);
  }
}

FaceMax LipschitzFaceMax(const TriangleMesh& mesh,
                         const std::function<double(const Eigen::Vector3d&)>& fn, double coarse,
                         double fine, double refine_above, double stop_above) {
  KG_CHECK_ARG(fine > 0 && fine <= coarse, "need 0 < fine <= coarse, got fine ", fine, ", coarse ",
               coarse);
  FaceMax out;
  for (Eigen::Index f = 0; f < mesh.num_faces() && out.found <= stop_above; ++f) {
    const Eigen::Vector3d a = mesh.corner(f, 0), b = mesh.corner(f, 1), c = mesh.corner(f, 2);
    double face = 0.0;
    Eigen::Vector3d face_argmax = a;
    bool anchored = false;  // (last_p, last_v): the last point evaluated on this face
    Eigen::Vector3d last_p = a;
    double last_v = 0.0;
    auto eval = [&](const Eigen::Vector3d& p) {
      if (anchored && last_v + (p - last_p).norm() <= face) {
        ++out.skipped;
        return;
      }
      const double v = fn(p);
      last_p = p;
      last_v = v;
      anchored = true;
      if (v > face) {
        face = v;
        face_argmax = p;
      }
      ++out.points;
    };
    VisitTriangleGrid(a, b, c, coarse, eval);
    double bound = face + coarse / std::sqrt(2.0);
    if (bound > refine_above && fine < coarse && face <= stop_above) {
      VisitTriangleGrid(a, b, c, fine, eval);
      bound = face + fine / std::sqrt(2.0);
    }
    if (face > out.found) {
      out.found = face;
      out.argmax = face_argmax;
    }
    out.bound = std::max(out.bound, bound);
  }
  return out;
}

}  // namespace kg
