#include "view/episode_view.h"

#include <algorithm>
#include <cstdio>

#include "runtime/grasp/wsg50_geometry.h"
#include "sim/scene/table_mesh.h"

namespace kg::view {
namespace {

const Rgb kTable{0.78, 0.7, 0.58};
const Rgb kObject{0.62, 0.64, 0.68};
const Rgb kPath{0.1, 0.3, 0.85};
const Rgb kReference{0.1, 0.1, 0.1};
const Rgb kGrasp{0.1, 0.6, 0.2};

std::string Fixed(double v, int digits) {
  char text[64];
  std::snprintf(text, sizeof(text), "%.*f", digits, v);
  return text;
}

}  // namespace

ViewPage ViewEpisode(const Scene& scene, const ModelLibrary& library,
                     const SimEpisodeResult& result, const std::string& title) {
  const EpisodeResult& r = result.pipeline;
  ViewPage page(title);
  page.SetSubtitle("world frame W, metres; " +
                   std::string(result.success ? "SUCCESS" : "FAILURE: ") +
                   (result.success ? "" : ToString(result.cause)) + " -- " + result.detail);
  if (result.true_object >= 0) {
    page.AddInfo("target", result.true_name + ", detection " +
                               (result.detection_correct ? "correct" : "WRONG") + " (" +
                               Fixed(1000 * result.translation_error, 1) + " mm, " +
                               Fixed(result.axis_error * 180 / M_PI, 2) + " deg)");
  }
  page.AddInfo("object rose", Fixed(result.object_rise, 3) + " m");
  page.AddInfo("perception", Fixed(r.perception_ms, 1) + " ms to the first motion");
  page.AddInfo("time", Fixed(result.sim_time, 2) + " s simulated, " + Fixed(result.wall_s, 2) +
                           " s wall clock");

  page.BeginGroup("table and objects (true poses)");
  page.AddMesh(TableMesh(scene.table), Pose::Identity(), kTable);
  for (const SceneObject& o : scene.objects) {
    if (!o.geometry.mesh.empty()) page.AddMesh(o.geometry.mesh, o.X_WO, kObject);
  }
  page.AddArrow(scene.X_WB.translation(), Eigen::Vector3d::UnitZ(), 0.3, {0.3, 0.3, 0.3});
  page.AddLabel(scene.X_WB.translation() + Eigen::Vector3d(0, 0, 0.32), "arm base",
                {0.3, 0.3, 0.3});

  page.BeginGroup("detections");
  for (std::size_t d = 0; d < r.perception.detections.size(); ++d) {
    const ObjectDetection& det = r.perception.detections[d];
    const Rgb color = PaletteColor(static_cast<int>(d));
    const ObjectModel& model = library[det.model];
    if (model.collision) page.AddMesh(model.collision->mesh, det.X_WO, color, 0.5);
    page.AddLabel(det.X_WO * Eigen::Vector3d(0, 0, 0.16),
                  det.object + " " + Fixed(det.score, 2) +
                      (static_cast<int>(d) == r.target ? " (target)" : ""),
                  color);
  }

  if (!r.trajectory.empty()) {
    Eigen::Matrix3Xd path(3, r.trajectory.size()), reference(3, r.trajectory.size());
    for (std::size_t i = 0; i < r.trajectory.size(); ++i) {
      path.col(i) = r.trajectory[i].p_WT;
      reference.col(i) = r.trajectory[i].p_WT_ref;
    }
    page.BeginGroup("tool path (solid) and reference (dashed)");
    page.AddPolyline(path, kPath);
    page.AddPolyline(reference, kReference, true);
    page.AddInfo("tool path", std::to_string(r.trajectory.size()) + " samples over " +
                                  Fixed(r.trajectory.back().t - r.trajectory.front().t, 2) + " s");
  }

  if (r.grasp) {
    const SelectedGrasp& g = *r.grasp;
    page.BeginGroup("chosen grasp");
    Grasp at_W = g.grasp;
    at_W.X_OG = g.X_WG;
    page.AddGrasps({at_W}, Pose::Identity(), Wsg50Geometry{}, 1);
    page.AddArrow(g.X_WP.translation(), g.X_WG.translation() - g.X_WP.translation(),
                  std::max(g.standoff, 1e-3), kGrasp);
    page.AddLabel(g.X_WP.translation(), "pre-grasp", kGrasp);
    page.AddLabel(g.X_WL.translation(), "lift", kGrasp);
    page.AddInfo("grasp", "#" + std::to_string(g.grasp_index) + ", score " +
                              Fixed(g.grasp.score, 3) + ", approach " +
                              Fixed(g.approach_angle * 180 / M_PI, 1) + " deg off vertical");
  }

  // The time line: control-clock time where the stage ran the arm, wall
  // clock for perception and selection (they take no control time).
  double t = 0;
  for (const StageRecord& s : r.stages) {
    const double dt = s.clock_s > 0 ? s.clock_s : 1e-3 * s.wall_ms;
    page.AddStage(std::string(ToString(s.state)) + " " + Fixed(dt, 2) + " s", t, t + dt, !s.failed);
    t += dt;
  }
  if (!scene.objects.empty()) {
    const Eigen::Vector3d target = scene.objects.front().X_WO.translation();
    page.SetCamera(scene.X_WB.translation() + Eigen::Vector3d(-0.6, -0.9, 0.7), target,
                   Eigen::Vector3d::UnitZ());
  }
  return page;
}

}  // namespace kg::view
