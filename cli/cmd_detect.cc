// kgrasp detect --bundles DIR (--cloud FILE.pcd|.ply | --depth D.png
// --intrinsics K.json) [--json]: table-top segmentation, then PPF pose
// detection against every bundle's model and the pipeline's decision per
// cluster: upright prior, snapping, verification, or "unknown"
// (runtime/perception/cloud_detection.h). A cloud without a table (one
// object, or a cluster cut out by hand) is treated as a single cluster.
// Poses are in the frame of the cloud (the camera frame for a sensor cloud:
// X_CO).

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <future>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/command_registry.h"
#include "cli/command_table.h"
#include "runtime/common/error.h"
#include "runtime/common/huge_page_heap.h"
#include "runtime/perception/cloud_detection.h"
#include "runtime/perception/ppf_model_folder.h"
#include "runtime/perception/sensor_cloud.h"

namespace kg::cli {
namespace {

struct Options {
  std::string bundles;
  std::string cloud;
  std::string depth;
  std::string intrinsics;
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
  const auto t_start = std::chrono::steady_clock::now();
  // A one-shot process that fills about 40 MB: the heap grows once, on
  // transparent huge pages (runtime/common/huge_page_heap.h).
  ReserveHugePageHeap(std::size_t{64} << 20);
  if (opt.viewpoint.size() != 3) throw ArgumentError("--viewpoint: expected x,y,z");
  if (opt.cloud.empty() && opt.depth.empty())
    throw ArgumentError("give --cloud F.pcd|F.ply or --depth D.png --intrinsics K.json");
  const SensorSource source{opt.cloud, opt.depth, opt.intrinsics};
  CloudDetectionOptions options;
  const std::optional<CloudUnit> units = ParseCloudUnit(opt.units);
  if (!units) throw ArgumentError("--units: expected m, mm or auto, got '" + opt.units + "'");
  options.units = *units;
  options.viewpoint = Eigen::Vector3f(opt.viewpoint[0], opt.viewpoint[1], opt.viewpoint[2]);
  options.segment_table = !opt.no_table;
  options.source = source.name();

  // The cloud is read and segmented on a second core while the bundles load
  // on this one (a bad bundle folder is still the error reported first).
  std::future<CloudSegmentation> scene = std::async(
      std::launch::async, [&] { return SegmentCloud(ReadSensorCloud(source), options); });
  const PpfModelFolder folder = LoadPpfModelFolder(opt.bundles);
  for (const auto& f : folder.skipped)
    std::cerr << "kgrasp detect: " << f.string() << " has no ppf section, skipped\n";
  for (const auto& name : folder.detection_only)
    std::cerr << "kgrasp detect: " << name << " is detection only: its bundle has no grasps\n";
  const CloudDetection r = DetectCloud(folder.models, scene.get(), options);

  const TableTopResult& table = r.table;
  nlohmann::json out;
  out["cloud"] = source.name();
  out["units"] = ToString(r.units);
  out["points"] = r.points;
  out["models"] = nlohmann::json::array();
  for (const auto& m : folder.models) out["models"].push_back(m->name());
  out["detection_only"] = folder.detection_only;
  out["table"] = {{"status", ToString(table.status)}, {"normal", nullptr}, {"offset", nullptr}};
  if (table.status != TableTopStatus::kNoPlane) {
    out["table"]["normal"] = {table.normal.x(), table.normal.y(), table.normal.z()};
    out["table"]["offset"] = table.offset;
  }
  if (!opt.json) {
    std::printf("%s: %lld points, units %s; models:", source.name().c_str(),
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
    const ClusterInterpretation& ci = r.clusters[c].interpretation;
    nlohmann::json jc = {{"index", c},
                         {"points", indices.size()},
                         {"scene_surflets", d_c.scene.kept_points},
                         {"hypotheses", d_c.detections.size()},
                         {"detection_ms", d_c.timings.detection_ms()},
                         {"prepare_ms", d_c.timings.prepare_ms}};
    if (!ci.has_candidate) {
      jc["detection"] = nullptr;
      if (!opt.json) std::printf("cluster %zu (%zu points): no pose proposed\n", c, indices.size());
      out["clusters"].push_back(jc);
      continue;
    }
    const SceneFit& v = ci.verification;
    nlohmann::json jd = {{"object", ci.object},       {"score", v.score},
                         {"candidate", ci.candidate}, {"detector_score", ci.detector_score},
                         {"support", v.support},      {"violation", v.violation},
                         {"explained", v.explained},  {"size_ok", v.size_ok},
                         {"model_top", v.model_top},  {"cluster_top", v.cluster_top},
                         {"visible", v.visible},      {"observed", v.observed},
                         {"snapped", ci.snapped},     {"turned_over", ci.turned_over},
                         {"X_SO", PoseJson(ci.X_SO)}};
    if (table.status != TableTopStatus::kNoPlane) {
      jd["tilt_deg"] =
          AngleBetween(ci.X_SO.linear().col(2), table.normal.cast<double>()) * 180.0 / M_PI;
    }
    jc["detection"] = jd;
    if (!opt.json) {
      const Eigen::Vector3d t = ci.X_SO.translation();
      const Eigen::Vector3d z = ci.X_SO.linear().col(2);
      std::printf(
          "cluster %zu (%zu points): %-12s score %.2f (support %.2f, explained %.2f, violation "
          "%.2f%s%s)  position (%.4f, %.4f, %.4f) m  axis (%.3f, %.3f, %.3f)  %.1f ms\n",
          c, indices.size(), ci.object.c_str(), v.score, v.support, v.explained, v.violation,
          ci.known ? "" : (", best " + ci.candidate).c_str(), v.size_ok ? "" : ", size gate", t.x(),
          t.y(), t.z(), z.x(), z.y(), z.z(), d_c.timings.prepare_ms + d_c.timings.detection_ms());
    }
    out["clusters"].push_back(jc);
  }
  const double total_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t_start).count();
  out["timing_ms"] = {
      {"segmentation", r.segmentation_ms}, {"detection", r.detection_ms}, {"total", total_ms}};
  if (!opt.json) {
    std::printf("timing: segmentation %.1f ms, detection %.1f ms, total %.1f ms\n",
                r.segmentation_ms, r.detection_ms, total_ms);
  }
  if (opt.json) std::printf("%s\n", out.dump(2).c_str());
  return 0;
}

const Registrar kReg("detect", TopLevelDescription("detect"), [](CLI::App& app) -> RunFn {
  auto opt = std::make_shared<Options>();
  app.add_option("--bundles", opt->bundles, "folder of model bundles (*.h5)")->required();
  CLI::Option* cloud = app.add_option("--cloud", opt->cloud, "point cloud (.pcd or .ply)");
  CLI::Option* depth =
      app.add_option("--depth", opt->depth, "16-bit depth PNG (with --intrinsics)");
  CLI::Option* intrinsics =
      app.add_option("--intrinsics", opt->intrinsics,
                     "JSON: fx, fy, cx, cy, width, height, depth_scale (metres per unit, 0.001)");
  cloud->excludes(depth);
  depth->needs(intrinsics);
  intrinsics->needs(depth);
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
