#pragma once
// A self-contained HTML page with a 3-D view: what to draw is collected here
// (meshes, points, boxes, lines, labels, planes, arrows, WSG 50 grasps, the
// stages of an episode on a time line), Html() writes one file that holds
// the drawing, the viewer script and three.js (viewer_script.h): it opens in
// a browser without network. Geometry travels as base64 little-endian
// Float32 / Uint32 / Uint8 arrays (a 16k-triangle mesh is about 0.3 MB).
//
//   ViewPage page("mug");
//   page.BeginGroup("mesh");
//   page.AddMesh(mesh_O, Pose::Identity(), {0.6, 0.6, 0.6});
//   WriteFileAtomically("mug.html", page.Html());
//
// Every position is in the page's world frame W, metres; items given in a
// frame F take its pose X_WF. The viewer looks along the scene with `up` up
// (default +z of W).

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "runtime/geometry/pose.h"
#include "runtime/geometry/triangle_mesh.h"
#include "runtime/grasp/grasp.h"
#include "runtime/grasp/oriented_box.h"
#include "runtime/grasp/wsg50_geometry.h"

namespace kg::view {

// A colour, components in [0, 1].
struct Rgb {
  double r = 0, g = 0, b = 0;
};
// A qualitative palette (tab10); the index wraps around.
Rgb PaletteColor(int i);

class ViewPage {
 public:
  explicit ViewPage(std::string title);

  void SetSubtitle(std::string subtitle);
  // One row of the page's table of figures.
  void AddInfo(const std::string& key, const std::string& value);
  // The camera's start: at p_WC looking at p_WT, `up` up. Without it the
  // viewer frames everything drawn, from above and in front, +z up.
  void SetCamera(const Eigen::Vector3d& p_WC, const Eigen::Vector3d& p_WT,
                 const Eigen::Vector3d& up);

  // Starts a group: one check box in the page shows or hides its items.
  // The Add* functions below add to the last group (a first one, "scene",
  // when none was begun).
  void BeginGroup(const std::string& name, bool visible = true);

  // A triangle mesh given in frame F; `edges` draws its feature edges too.
  void AddMesh(const TriangleMesh& mesh_F, const Pose& X_WF, Rgb color, double opacity = 1.0,
               bool edges = false);
  // Points (3 x N) in W; `colors` one per point (3 x N, [0, 1]) or empty for
  // `color`. `size_m` is the drawn size in metres. Throws kg::ArgumentError
  // when `colors` is neither empty nor 3 x N.
  void AddPoints(const Eigen::Matrix3Xf& p_W, const Eigen::Matrix3Xf& colors, Rgb color,
                 double size_m);
  // Oriented boxes given in frame F, as wire frames.
  void AddBoxes(const std::vector<OrientedBox>& boxes_F, const Pose& X_WF, Rgb color,
                double opacity = 1.0);
  // A polyline through the columns of p_W (3 x N); `dashed` for a reference.
  void AddPolyline(const Eigen::Matrix3Xd& p_W, Rgb color, bool dashed = false);
  // A text label at p_W that stays readable whichever way the view turns.
  void AddLabel(const Eigen::Vector3d& p_W, const std::string& text, Rgb color);
  // A square of side `size_m` centred at p_W with unit normal n_W, half
  // transparent, with a grid.
  void AddPlane(const Eigen::Vector3d& n_W, const Eigen::Vector3d& p_W, double size_m, Rgb color,
                double opacity = 0.15);
  // An arrow from p_W along d_W, `length_m` long.
  void AddArrow(const Eigen::Vector3d& p_W, const Eigen::Vector3d& d_W, double length_m, Rgb color);
  // The WSG 50 at each grasp (grasps in frame F, best first as a GraspSet
  // holds them), its fingers at the grasp's contact width, coloured by
  // score; the page's slider shows the best k, `shown` at the start.
  void AddGrasps(const std::vector<Grasp>& grasps_F, const Pose& X_WF, const Wsg50Geometry& gripper,
                 int shown);
  // A stage on the page's time line, seconds from the episode's start.
  void AddStage(const std::string& name, double start_s, double end_s, bool ok);

  // The page: UTF-8 HTML, the drawing as JSON, the viewer script inline.
  std::string Html() const;
  // Items added so far, over every group.
  int item_count() const { return items_; }

 private:
  nlohmann::json& Items();

  std::string title_;
  nlohmann::json data_;
  int items_ = 0;
};

}  // namespace kg::view
