#include "bench/experiment/episode_figures.h"

#include <vector>

#include "sim/camera/sim_camera.h"

namespace kg {

viz::Figure EpisodeCameraFigure(const Scene& scene, const SimEpisodeOptions& options,
                                const ModelLibrary& library, const SimEpisodeResult& result) {
  SimCamera camera(scene, options.camera);
  PointCloud cloud;
  camera.Capture(cloud);
  const CameraIntrinsics& K = camera.intrinsics();
  Eigen::MatrixXf depth(K.height, K.width);
  for (int v = 0; v < K.height; ++v) {
    for (int u = 0; u < K.width; ++u) depth(v, u) = cloud.points(2, v * K.width + u);
  }
  viz::Figure fig(900, 700);
  viz::Panel& p = fig.panel();
  p.SetTitle("camera view (depth) with detections");
  p.SetEqualAspect(true);
  p.SetLimits(0, K.width, -K.height, 0);
  p.Image(depth, 0, K.width, -K.height, 0, 0.6f, 1.4f);
  const Pose X_CW = camera.pose().inverse();
  auto project = [&](const Eigen::Vector3d& p_W, std::vector<double>& us, std::vector<double>& vs) {
    const Eigen::Vector3d p_C = X_CW * p_W;
    if (p_C.z() <= 0) return;
    us.push_back(K.fx * p_C.x() / p_C.z() + K.cx);
    vs.push_back(-(K.fy * p_C.y() / p_C.z() + K.cy));
  };
  const auto& detections = result.pipeline.perception.detections;
  for (size_t k = 0; k < detections.size(); ++k) {
    const ObjectModel& m = library[detections[k].model];
    std::vector<double> us, vs;
    for (Eigen::Index i = 0; i < m.ppf->points().cols(); ++i) {
      project(detections[k].X_WO * m.ppf->points().col(i).cast<double>(), us, vs);
    }
    p.Scatter(us, vs, viz::Palette(static_cast<int>(k) + 1), 1.5, detections[k].object);
  }
  if (result.pipeline.grasp) {
    std::vector<double> us, vs;
    project(result.pipeline.grasp->X_WG.translation(), us, vs);
    p.Scatter(us, vs, viz::Color{1, 0, 0, 1}, 5.0, "grasp centre");
  }
  return fig;
}

viz::Figure EpisodeTrajectoryFigure(const SimEpisodeResult& result) {
  viz::Figure fig(1200, 500, 1, 2);
  std::vector<double> t, z, zr, x, y, xr, yr;
  for (const TrajectorySample& s : result.pipeline.trajectory) {
    t.push_back(s.t);
    x.push_back(s.p_WT.x());
    y.push_back(s.p_WT.y());
    z.push_back(s.p_WT.z());
    xr.push_back(s.p_WT_ref.x());
    yr.push_back(s.p_WT_ref.y());
    zr.push_back(s.p_WT_ref.z());
  }
  viz::Panel& top = fig.panel(0, 0);
  top.SetTitle("tool path, top view (W)");
  top.SetLabels("x (m)", "y (m)");
  top.SetEqualAspect(true);
  top.Line(xr, yr, viz::kGrey, 1.0, "reference");
  top.Line(x, y, viz::Palette(0), 1.5, "measured");
  viz::Panel& height = fig.panel(0, 1);
  height.SetTitle("tool height over time");
  height.SetLabels("t (s)", "z (m)");
  height.Line(t, zr, viz::kGrey, 1.0, "reference");
  height.Line(t, z, viz::Palette(0), 1.5, "measured");
  return fig;
}

}  // namespace kg
