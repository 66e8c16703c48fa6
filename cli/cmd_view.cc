// kgrasp view (BUNDLE.h5 | --cloud F --bundles DIR) -o F.html: one
// self-contained HTML page with a 3-D view (three.js, embedded: it opens
// without network) of a model bundle (view/bundle_view.h) or of a cloud with
// what `kgrasp detect` finds in it (view/detection_view.h).

#include <cstdio>
#include <memory>

#include "cli/command_registry.h"
#include "cli/command_table.h"
#include "runtime/common/atomic_file.h"
#include "runtime/common/error.h"
#include "view/bundle_view.h"
#include "view/detection_view.h"

namespace kg::cli {
namespace {

struct Options {
  std::string bundle;
  std::string cloud;
  std::string depth;
  std::string intrinsics;
  std::string bundles;
  std::string output;
  std::string units = "auto";
  std::vector<float> viewpoint = {0, 0, 0};
  bool no_table = false;
  view::BundleViewOptions bundle_view;
  int max_points = view::DetectionViewOptions().max_points;
};

int Run(const Options& opt) {
  const bool scene = !opt.cloud.empty() || !opt.depth.empty();
  if (scene == !opt.bundle.empty())
    throw ArgumentError("give a bundle file, or --cloud F (or --depth D) with --bundles DIR");
  if (scene && opt.bundles.empty()) throw ArgumentError("--cloud/--depth need --bundles DIR");
  if (opt.viewpoint.size() != 3) throw ArgumentError("--viewpoint: expected x,y,z");
  CheckOutputFolder(opt.output);
  if (!scene) {
    const view::BundleView v = view::ViewBundle(opt.bundle, opt.bundle_view);
    const std::string html = v.page.Html();
    WriteFileAtomically(opt.output, html);
    std::printf("%s: %s, %d triangles, %d convex pieces, %d BADGr boxes, %d grasps: %.2f MB\n",
                opt.output.c_str(), v.object.c_str(), v.triangles, v.pieces, v.boxes, v.grasps,
                html.size() / 1e6);
    return 0;
  }
  view::DetectionViewOptions options;
  const std::optional<CloudUnit> units = ParseCloudUnit(opt.units);
  if (!units) throw ArgumentError("--units: expected m, mm or auto, got '" + opt.units + "'");
  options.detection.units = *units;
  options.detection.viewpoint =
      Eigen::Vector3f(opt.viewpoint[0], opt.viewpoint[1], opt.viewpoint[2]);
  options.detection.segment_table = !opt.no_table;
  options.max_points = opt.max_points;
  const view::DetectionView v =
      view::ViewDetection(SensorSource{opt.cloud, opt.depth, opt.intrinsics}, opt.bundles, options);
  const std::string html = v.page.Html();
  WriteFileAtomically(opt.output, html);
  int known = 0;
  for (const ClusterDetection& c : v.detection.clusters) known += c.interpretation.known ? 1 : 0;
  std::printf("%s: %d of %lld points, %zu cluster(s), %d known: %.2f MB\n", opt.output.c_str(),
              v.points_drawn, static_cast<long long>(v.detection.points),
              v.detection.clusters.size(), known, html.size() / 1e6);
  return 0;
}

const Registrar kReg("view", TopLevelDescription("view"), [](CLI::App& app) -> RunFn {
  auto opt = std::make_shared<Options>();
  app.add_option("bundle", opt->bundle, "model bundle (.h5) to draw");
  CLI::Option* cloud = app.add_option("--cloud", opt->cloud, "point cloud (.pcd or .ply)");
  CLI::Option* depth =
      app.add_option("--depth", opt->depth, "16-bit depth PNG (with --intrinsics)");
  CLI::Option* intrinsics = app.add_option("--intrinsics", opt->intrinsics,
                                           "JSON: fx, fy, cx, cy, width, height, depth_scale");
  cloud->excludes(depth);
  depth->needs(intrinsics);
  intrinsics->needs(depth);
  app.add_option("--bundles", opt->bundles, "with --cloud: folder of model bundles (*.h5)");
  app.add_option("-o,--output", opt->output, "HTML page to write")->required();
  app.add_option("--units", opt->units, "with --cloud: units of the cloud, m, mm or auto");
  app.add_option("--viewpoint", opt->viewpoint, "with --cloud: sensor origin (default 0,0,0)")
      ->delimiter(',')
      ->expected(3);
  app.add_flag("--no-table", opt->no_table, "with --cloud: skip segmentation, one object");
  app.add_option("--max-points", opt->max_points, "with --cloud: cloud points drawn at most")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--grasps", opt->bundle_view.max_grasps,
                 "with a bundle: best grasps written into the page (0: all)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--shown", opt->bundle_view.shown_grasps,
                 "with a bundle: grasps the rank slider starts at")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  return [opt] { return Run(*opt); };
});

}  // namespace
}  // namespace kg::cli
