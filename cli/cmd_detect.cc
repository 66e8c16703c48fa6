// kgrasp detect --bundles DIR --cloud FILE.pcd|.ply [--json]: table-top
// segmentation, then PPF pose detection against every bundle's model, one
// result per cluster (runtime/perception/cloud_detection.h). A cloud without
// a table (one object, or a cluster cut out by hand) is treated as a single
// cluster. Poses are in the frame of the cloud (the camera frame for a sensor
// cloud: X_CO).

#include <Eigen/Geometry>
#include <cstdio>
#include <future>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/command_registry.h"
#include "cli/command_table.h"
#include "runtime/cloud_io/point_cloud_file.h"
#include "runtime/common/error.h"
#include "runtime/common/huge_page_heap.h"
#include "runtime/perception/cloud_detection.h"
#include "runtime/perception/ppf_model_folder.h"

namespace kg::cli {
namespace {

struct Options {
  std::string bundles;
  std::string cloud;
  std::string units = "auto";
  std::vector<float> viewpoint = {0, 0, 0};
  bool json = false;
  bool no_table = false;
};

nlohmann::json PoseJson(const Pose& X) {
  const Eigen::Quaterniond q(X.linear());
  nlohmann::json m = nlohmann::json::array();
  for (int r = 0; r < 4; ++r)
    m.push_back({X.matrix()(r, 0), X.matrix()(r, 1), X.matrix()(r, 2), X.matrix()(r, 3)});
  return {{"matrix", m},
          {"translation", {X.translation().x(), X.translation().y(), X.translation().z()}},
          {"quaternion_wxyz", {q.w(), q.x(), q.y(), q.z()}},
          {"z_axis", {X.linear()(0, 2), X.linear()(1, 2), X.linear()(2, 2)}}};
}

int Run(const Options& opt) {
  // A one-shot process that fills about 40 MB: the heap grows once, on
  // transparent huge pages (runtime/common/huge_page_heap.h).
  ReserveHugePageHeap(std::size_t{64} << 20);
  if (opt.viewpoint.size() != 3) throw ArgumentError("--viewpoint: expected x,y,z");
  CloudDetectionOptions options;
  const std::optional<CloudUnit> units = ParseCloudUnit(opt.units);
  if (!units) throw ArgumentError("--units: expected m, mm or auto, got '" + opt.units + "'");
  options.units = *units;
  options.viewpoint = Eigen::Vector3f(opt.viewpoint[0], opt.viewpoint[1], opt.viewpoint[2]);
  options.segment_table = !opt.no_table;

  // The cloud is read and segmented on a second core while the bundles load
  // on this one (a bad bundle folder is still the error reported first).
  std::future<CloudSegmentation> scene = std::async(std::launch::async, [&] {
    return SegmentCloud(ReadPointCloud(opt.cloud, LengthUnit::kMetres), options);
  });
  const PpfModelFolder folder = LoadPpfModelFolder(opt.bundles);
  for (const auto& f : folder.skipped)
    std::cerr << "kgrasp detect: " << f.string() << " has no ppf section, skipped\n";
  for (const auto& name : folder.detection_only)
    std::cerr << "kgrasp detect: " << name << " is detection only: its bundle has no grasps\n";
  const CloudDetection r = DetectCloud(folder.models, scene.get(), options);

  const TableTopResult& table = r.table;
  nlohmann::json out;
  out["cloud"] = opt.cloud;
  out["units"] = ToString(r.units);
  out["points"] = r.points;
  out["models"] = nlohmann::json::array();
  for (const auto& m : folder.models) out["models"].push_back(m->name());
  out["detection_only"] = folder.detection_only;
  out["table"] = {{"status", ToString(table.status)}};
  if (table.status != TableTopStatus::kNoPlane) {
    out["table"]["normal"] = {table.normal.x(), table.normal.y(), table.normal.z()};
    out["table"]["offset"] = table.offset;
  }
  if (!opt.json) {
    std::printf("%s: %lld points, units %s; models:", opt.cloud.c_str(),
                static_cast<long long>(r.points), std::string(ToString(r.units)).c_str());
    for (const auto& m : folder.models) std::printf(" %s", m->name().c_str());
    std::printf("\n");
    if (table.status == TableTopStatus::kNoPlane) {
      std::printf("no table: the whole cloud is one cluster\n");
    } else {
      std::printf("table: normal (%.3f, %.3f, %.3f), offset %.3f m, %zu cluster(s)%s\n",
                  table.normal.x(), table.normal.y(), table.normal.z(), table.offset,
                  r.clusters.size(),
                  table.status == TableTopStatus::kEmptyScene ? " (empty scene)" : "");
    }
  }
  out["clusters"] = nlohmann::json::array();
  for (std::size_t c = 0; c < r.clusters.size(); ++c) {
    const std::vector<int>& indices = r.clusters[c].indices;
    const DetectionResult& d_c = r.clusters[c].result;
    nlohmann::json jc = {{"index", c},
                         {"points", indices.size()},
                         {"scene_surflets", d_c.scene.kept_points},
                         {"detection_ms", d_c.timings.detection_ms()},
                         {"prepare_ms", d_c.timings.prepare_ms}};
    if (d_c.detections.empty()) {
      jc["detection"] = nullptr;
      if (!opt.json)
        std::printf("cluster %zu (%zu points): no object recognised\n", c, indices.size());
    } else {
      const Detection& d = d_c.detections[0];
      jc["detection"] = {{"object", d.object},   {"score", d.score},
                         {"fitness", d.fitness}, {"coverage", d.coverage},
                         {"refined", d.refined}, {"X_SO", PoseJson(d.X_SO)}};
      if (!opt.json) {
        const Eigen::Vector3d t = d.X_SO.translation();
        const Eigen::Vector3d z = d.X_SO.linear().col(2);
        const Eigen::Quaterniond q(d.X_SO.linear());
        std::printf(
            "cluster %zu (%zu points): %-12s score %.2f  position (%.4f, %.4f, %.4f) m  axis "
            "(%.3f, %.3f, %.3f)  "
            "q_wxyz (%.4f, %.4f, %.4f, %.4f)  %.1f ms\n",
            c, indices.size(), d.object.c_str(), d.score, t.x(), t.y(), t.z(), z.x(), z.y(), z.z(),
            q.w(), q.x(), q.y(), q.z(), d_c.timings.prepare_ms + d_c.timings.detection_ms());
      }
    }
    out["clusters"].push_back(jc);
  }
  if (opt.json) std::printf("%s\n", out.dump(2).c_str());
  return 0;
}

const Registrar kReg("detect", TopLevelDescription("detect"), [](CLI::App& app) -> RunFn {
  auto opt = std::make_shared<Options>();
  app.add_option("--bundles", opt->bundles, "folder of model bundles (*.h5)")->required();
  app.add_option("--cloud", opt->cloud, "point cloud (.pcd or .ply)")->required();
  app.add_option("--units", opt->units, "units of the cloud: m, mm or auto (default)");
  app.add_option("--viewpoint", opt->viewpoint, "sensor origin in the cloud frame (default 0,0,0)")
      ->delimiter(',')
      ->expected(3);
  app.add_flag("--no-table", opt->no_table, "skip segmentation: the cloud is one object");
  app.add_flag("--json", opt->json, "print JSON instead of text");
  return [opt] { return Run(*opt); };
});

}  // namespace
}  // namespace kg::cli
