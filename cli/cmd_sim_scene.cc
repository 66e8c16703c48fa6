// kgrasp sim scene --scene FILE --png OUT.png [--pcd OUT.pcd]: renders the
// simulated Xtion's view of a scene (depth as a false-colour picture, the
// organised cloud as PCD or PLY). --random NAMES makes a seeded random scene
// instead of reading one (--save-scene writes it out). The frames and the
// picture: bench/sim/scene_frames.h.

#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <vector>

#include "bench/sim/scene_frames.h"
#include "cli/command_registry.h"
#include "cli/progress_line.h"
#include "runtime/cloud_io/point_cloud_file.h"
#include "runtime/common/atomic_file.h"
#include "runtime/common/error.h"
#include "sim/camera/sim_camera.h"
#include "sim/scene/random_scene.h"
#include "sim/scene/scene_geometry.h"
#include "sim/scene/scene_io.h"

namespace kg::cli {
namespace {

struct Options {
  std::string scene;
  std::string random;
  std::string bundles = "out/bundles";
  std::string png;
  std::string pcd;
  std::string save_scene;
  std::string units = "m";
  unsigned seed = 0;
  bool seed_given = false;
  bool no_noise = false;
  double noise_scale = 1.0;
  int threads = 1;
  int frames = 1;
};

std::vector<std::string> SplitNames(const std::string& list) {
  std::vector<std::string> names;
  std::stringstream in(list);
  for (std::string name; std::getline(in, name, ',');) {
    if (name.empty()) throw ArgumentError("--random: empty object name in '" + list + "'");
    names.push_back(name);
  }
  return names;
}

Scene MakeScene(const Options& opt) {
  if (!opt.scene.empty()) {
    Scene scene = ReadSceneFile(opt.scene);
    LoadSceneGeometry(scene, opt.bundles);
    if (opt.seed_given) scene.seed = opt.seed;
    return scene;
  }
  std::vector<SceneObject> objects;
  for (const std::string& name : SplitNames(opt.random)) {
    SceneObject o;
    o.name = name;
    const ObjectGeometry g = LoadObjectGeometry(opt.bundles, name);
    o.geometry = g.geometry;
    o.symmetry = g.symmetry;
    objects.push_back(std::move(o));
  }
  RandomSceneOptions random;
  random.X_WB = Translation(Eigen::Vector3d(0, 0, random.table.height));
  random.seed = opt.seed;
  try {
    return GenerateRandomScene(objects, random);
  } catch (const ArgumentError& e) {
    throw ArgumentError(std::string("--random: ") + e.what());
  }
}

int Run(const Options& opt) {
  if (opt.scene.empty() == opt.random.empty()) {
    throw ArgumentError("give exactly one of --scene FILE and --random NAMES");
  }
  const std::optional<LengthUnit> unit = ParseLengthUnit(opt.units);
  if (!unit) throw ArgumentError("--units: expected 'm' or 'mm', got '" + opt.units + "'");
  if (opt.frames < 1) throw ArgumentError("--frames: expected >= 1");
  if (!(opt.noise_scale >= 0)) throw ArgumentError("--noise-scale: expected >= 0");
  if (opt.threads < 0) throw ArgumentError("--threads: expected >= 0");

  const Scene scene = MakeScene(opt);
  SimCameraOptions camera_options;
  camera_options.noise.enabled = !opt.no_noise;
  camera_options.noise.axial_scale *= opt.noise_scale;
  camera_options.noise.lateral_sigma_px *= opt.noise_scale;
  camera_options.threads = opt.threads;
  SimCamera camera(scene, camera_options);

  ProgressLine progress;
  const SceneFrames frames = CaptureSceneFrames(camera, opt.frames, [&](int done, int total) {
    if (total > 1) progress.Update("frame " + std::to_string(done) + "/" + std::to_string(total));
  });
  progress.Finish();
  const PointCloud& cloud = frames.cloud;

  if (!opt.save_scene.empty()) WriteSceneFile(scene, opt.save_scene);
  if (!opt.png.empty())
    WriteFileAtomically(opt.png, SceneFrameFigure(cloud, frames.labels, scene).EncodePng());
  if (!opt.pcd.empty()) {
    CloudWriteOptions write;
    write.unit = *unit;
    write.X_WS = scene.X_WC;
    WritePointCloud(opt.pcd, cloud, write);
  }

  const Eigen::Vector3d p = scene.X_WC.translation();
  std::cout << std::fixed << std::setprecision(3) << "scene        "
            << (opt.scene.empty() ? "random (seed " + std::to_string(opt.seed) + ")" : opt.scene)
            << "\n"
            << "camera       Xtion PRO model, " << cloud.width << " x " << cloud.height
            << ", fx = fy = " << camera.intrinsics().fx << " px, at (" << p.x() << ", " << p.y()
            << ", " << p.z() << ") m, noise " << (opt.no_noise ? "off" : "on") << " (scale "
            << opt.noise_scale << "), seed " << scene.seed << "\n"
            << "returns      " << camera.last_capture().valid_points << " of " << cloud.size()
            << " pixels (table " << frames.table_points << ")\n";
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const Eigen::Vector3d q = scene.objects[i].X_WO.translation();
    std::cout << "  object " << i << "   " << scene.objects[i].name << " at (" << q.x() << ", "
              << q.y() << ", " << q.z() << "): " << frames.object_points[i] << " points\n";
  }
  std::cout << std::setprecision(2) << "frame time   median " << frames.median_wall_ms
            << " ms wall (min " << frames.min_wall_ms << "), " << frames.median_cpu_ms
            << " ms CPU (min " << frames.min_cpu_ms << ") over " << opt.frames << " frame(s), "
            << camera_options.threads << " thread(s)\n";
  if (!opt.save_scene.empty()) std::cout << "wrote        " << opt.save_scene << "\n";
  if (!opt.png.empty()) std::cout << "wrote        " << opt.png << "\n";
  if (!opt.pcd.empty()) std::cout << "wrote        " << opt.pcd << " (" << opt.units << ")\n";
  return 0;
}

const Registrar kReg(
    "sim scene", "Render the simulated Xtion's depth view of a scene to PNG and PCD/PLY",
    [](CLI::App& app) -> RunFn {
      auto opt = std::make_shared<Options>();
      app.add_option("--scene", opt->scene, "scene file (JSON)");
      app.add_option("--random", opt->random,
                     "comma-separated object names: a seeded random scene of these");
      app.add_option("--bundles", opt->bundles, "folder of <name>.h5 bundles")
          ->capture_default_str();
      app.add_option("--png", opt->png, "write the depth picture here");
      app.add_option("--pcd", opt->pcd,
                     "write the organised cloud here (.pcd or .ply, camera frame; PCD VIEWPOINT = "
                     "camera pose)");
      app.add_option("--units", opt->units, "units of the cloud file: m or mm")
          ->capture_default_str();
      app.add_option("--save-scene", opt->save_scene, "write the scene (JSON) here");
      auto* seed = app.add_option("--seed", opt->seed,
                                  "random scene seed; also replaces the scene's noise seed");
      app.add_flag("--no-noise", opt->no_noise, "exact ray-cast depth");
      app.add_option("--noise-scale", opt->noise_scale, "multiplies axial and lateral noise")
          ->capture_default_str();
      app.add_option("--threads", opt->threads, "threads for ray casting (0 = all cores)")
          ->capture_default_str();
      app.add_option("--frames", opt->frames, "capture this many frames (timing)")
          ->capture_default_str();
      return [opt, seed] {
        opt->seed_given = seed->count() > 0;
        return Run(*opt);
      };
    });

}  // namespace
}  // namespace kg::cli
