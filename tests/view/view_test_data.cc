#include "tests/view/view_test_data.h"

#include <cmath>

#include "learn/ppf/ppf_model_builder.h"
#include "runtime/bundle/bundle_sections.h"
#include "runtime/bundle/bundle_writer.h"
#include "runtime/bundle/mesh_section.h"
#include "runtime/cloud_io/point_cloud_file.h"
#include "runtime/grasp/grasp_set_io.h"
#include "runtime/ppf/ppf_model_io.h"
#include "sim/camera/sim_camera.h"
#include "sim/scene/camera_placement.h"
#include "tests/testing/ppf_test_shapes.h"

namespace kg::testing {
namespace {

constexpr double kR0 = 0.03, kR1 = 0.042, kHeight = 0.10;

// Grasps from the side at `n` yaws, closing across the frustum at mid-height.
GraspSet SideGrasps(int n) {
  const double h = 0.5 * kHeight, r = 0.5 * (kR0 + kR1);
  OrientedBox box;
  box.X_FB = Translation(Eigen::Vector3d(0, 0, h));
  box.half_extents = Eigen::Vector3d(kR1, kR1, h);
  std::vector<Grasp> grasps;
  for (int k = 0; k < n; ++k) {
    const double yaw = 2 * M_PI * k / n;
    const Eigen::Vector3d z(-std::cos(yaw), -std::sin(yaw), 0), x(-std::sin(yaw), std::cos(yaw), 0);
    Eigen::Matrix3d R;
    R << x, z.cross(x), z;
    Grasp g;
    g.X_OG = MakePose(R, Eigen::Vector3d(0, 0, h));
    g.standoff = 0.05;
    g.opening = 0.1;
    g.width = 2 * r;
    g.contact_a_O = g.X_OG.translation() - r * x;
    g.contact_b_O = g.X_OG.translation() + r * x;
    g.normal_a_O = -x;
    g.normal_b_O = x;
    g.score = 1.0 - 0.5 * k / n;
    g.force_closure = true;
    g.box = 0;
    g.face = 2 * (k % 2);
    grasps.push_back(g);
  }
  GraspSetInfo info;
  info.score_kind = "test scores";
  return GraspSet(std::move(grasps), {box}, info);
}

}  // namespace

void WriteFrustumBundle(const std::filesystem::path& path) {
  const TriangleMesh mesh = MakeFrustum(kR0, kR1, kHeight);
  PpfBuildOptions o;
  o.sampling_step_rel = 0.06;
  const PpfBuildResult ppf = BuildPpfModel(mesh, Symmetry::kContinuousZ, "frustum", o);
  BundleMeta meta;
  meta.name = "frustum";
  meta.symmetry = Symmetry::kContinuousZ;
  BundleWriter w(path, meta);
  h5::Group p = w.CreateSection(kPpfSection);
  WritePpfModel(p, ppf.model);
  h5::Group c = w.CreateSection(kCollisionSection);
  WriteCollisionGeometry(c, CollisionGeometry{mesh, {mesh}});
  h5::Group g = w.CreateSection(kGraspSection);
  WriteGraspSet(g, SideGrasps(24));
  w.Commit();
}

void WriteFrustumSceneCloud(const std::filesystem::path& path) {
  Scene scene;
  scene.X_WC = DefaultCameraPose(scene.table, scene.X_WB);
  SceneObject object;
  object.name = "frustum";
  object.geometry.mesh = MakeFrustum(kR0, kR1, kHeight);
  object.X_WO = Translation(
      Eigen::Vector3d(scene.table.centre.x(), scene.table.centre.y(), scene.table.height));
  scene.objects.push_back(object);
  SimCamera camera(scene, SimCameraOptions{});
  PointCloud cloud;
  camera.Capture(cloud);
  WritePointCloud(path, cloud);
}

}  // namespace kg::testing
