#include "bench/sim/scene_frames.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

#include "bench/stats/sample_stats.h"
#include "runtime/common/error.h"

namespace kg {

SceneFrames CaptureSceneFrames(SimCamera& camera, int frames, const SceneFramesProgress& progress) {
  KG_CHECK_ARG(frames >= 1, "frames must be >= 1, got ", frames);
  SceneFrames out;
  std::vector<double> wall_ms, cpu_ms;
  for (int f = 0; f < frames; ++f) {
    camera.CaptureLabelled(out.cloud, out.labels);
    wall_ms.push_back(camera.last_capture().ray_cast_ms);
    cpu_ms.push_back(camera.last_capture().cpu_ms);
    if (progress) progress(f + 1, frames);
  }
  out.median_wall_ms = Percentile(wall_ms, 0.5);
  out.min_wall_ms = *std::min_element(wall_ms.begin(), wall_ms.end());
  out.median_cpu_ms = Percentile(cpu_ms, 0.5);
  out.min_cpu_ms = *std::min_element(cpu_ms.begin(), cpu_ms.end());
  out.object_points.assign(camera.num_objects(), 0);
  for (int l : out.labels) {
    if (l >= 0) ++out.object_points[l];
    if (l == SimCamera::kTableLabel) ++out.table_points;
  }
  return out;
}

viz::Figure SceneFrameFigure(const PointCloud& cloud, const std::vector<int>& labels,
                             const Scene& scene) {
  const int w = cloud.width, h = cloud.height;
  KG_CHECK_ARG(static_cast<long long>(labels.size()) == static_cast<long long>(w) * h,
               "labels has ", labels.size(), " entries for ", w, " x ", h, " pixels");
  Eigen::MatrixXf depth(h, w), label_image(h, w);
  float zmin = INFINITY, zmax = -INFINITY;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const int i = v * w + u;
      depth(v, u) = cloud.points(2, i);
      label_image(v, u) = labels[i] == SimCamera::kNoReturnLabel ? NAN : labels[i] + 1.0f;
      if (std::isfinite(depth(v, u))) {
        zmin = std::min(zmin, depth(v, u));
        zmax = std::max(zmax, depth(v, u));
      }
    }
  }
  if (!(zmax > zmin)) zmin = 0, zmax = 1;
  viz::Figure fig(1320, 560, 1, 2);
  std::ostringstream title;
  title << std::fixed << std::setprecision(2) << "Simulated Xtion PRO, " << w << " x " << h << ", "
        << scene.objects.size() << " objects";
  fig.SetTitle(title.str());
  viz::Panel& left = fig.panel(0, 0);
  std::ostringstream depth_title;
  depth_title << std::fixed << std::setprecision(3) << "depth z, " << zmin << " m (dark) to "
              << zmax << " m (bright); black: no return";
  left.SetTitle(depth_title.str());
  left.SetLabels("u (px)", "-v (px)");
  left.SetEqualAspect(true);
  left.Image(depth, 0, w, -h, 0, zmin, zmax);
  viz::Panel& right = fig.panel(0, 1);
  right.SetTitle("source: table (dark) and objects 0.." +
                 std::to_string(std::max<int>(0, scene.objects.size() - 1)));
  right.SetLabels("u (px)", "-v (px)");
  right.SetEqualAspect(true);
  right.Image(label_image, 0, w, -h, 0, 0, std::max<double>(1, scene.objects.size()));
  return fig;
}

}  // namespace kg
