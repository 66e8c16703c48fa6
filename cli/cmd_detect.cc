// kgrasp detect --bundles DIR --cloud FILE.pcd|.ply [--json]: table-top
// segmentation, then PPF pose detection against every bundle's model, one
// result per cluster. A cloud without a table (one object, or a cluster cut
// out by hand) is treated as a single cluster. Poses are in the frame of the
// cloud (the camera frame for a sensor cloud: X_CO).

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "cli/command_registry.h"
#include "cli/command_table.h"
#include "runtime/bundle/bundle_reader.h"
#include "runtime/cloud_io/point_cloud_file.h"
#include "runtime/common/error.h"
#include "runtime/ppf/detector.h"
#include "runtime/ppf/ppf_model_io.h"
#include "runtime/segmentation/table_top_segmenter.h"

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

std::vector<std::shared_ptr<const PpfModel>> LoadModels(const std::filesystem::path& dir) {
  if (!std::filesystem::is_directory(dir)) throw InputError(dir.string() + ": not a folder");
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.is_regular_file() && e.path().extension() == ".h5") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  std::vector<std::shared_ptr<const PpfModel>> models;
  for (const auto& f : files) {
    const BundleReader reader(f);
    if (!reader.HasSection("ppf")) {
      std::cerr << "kgrasp detect: " << f.string() << " has no ppf section, skipped\n";
      continue;
    }
    auto model = std::make_shared<const PpfModel>(ReadPpfModel(reader.Section("ppf")));
    if (model->name() != reader.meta().name) {
      throw InputError(f.string() + ": ppf model of '" + model->name() + "' in the bundle of '" + reader.meta().name + "'");
    }
    models.push_back(std::move(model));
  }
  if (models.empty()) throw InputError(dir.string() + ": no bundle with a ppf section (*.h5)");
  return models;
}

nlohmann::json PoseJson(const Pose& X) {
  const Eigen::Quaterniond q(X.linear());
  nlohmann::json m = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) m.push_back({X.matrix()(r, 0), X.matrix()(r, 1), X.matrix()(r, 2), X.matrix()(r, 3)});
  return {{"matrix", m},
          {"translation", {X.translation().x(), X.translation().y(), X.translation().z()}},
          {"quaternion_wxyz", {q.w(), q.x(), q.y(), q.z()}},
          {"z_axis", {X.linear()(0, 2), X.linear()(1, 2), X.linear()(2, 2)}}};
}

int Run(const Options& opt) {
  if (opt.viewpoint.size() != 3) throw ArgumentError("--viewpoint: expected x,y,z");
  const std::vector<std::shared_ptr<const PpfModel>> models = LoadModels(opt.bundles);
  PointCloud cloud = ReadPointCloud(opt.cloud, LengthUnit::kMetres);
  std::string units = opt.units;
  if (units == "auto") {
    float extent = 0;
    for (Eigen::Index i = 0; i < cloud.size(); ++i) {
      if (cloud.valid(i)) extent = std::max(extent, cloud.points.col(i).cwiseAbs().maxCoeff());
    }
    // No table-top scene spans 50 m; coordinates that large are millimetres.
    units = extent > 50.0f ? "mm" : "m";
  } else if (units != "m" && units != "mm") {
    throw ArgumentError("--units: expected m, mm or auto, got '" + opt.units + "'");
  }
  if (units == "mm") cloud.points *= 0.001f;
  const Eigen::Vector3f viewpoint(opt.viewpoint[0], opt.viewpoint[1], opt.viewpoint[2]);

  TableTopResult table;
  table.status = TableTopStatus::kNoPlane;
  if (!opt.no_table) {
    TableTopOptions seg;
    seg.viewpoint = viewpoint;
    table = SegmentTableTop(cloud, seg);
  }
  std::vector<std::vector<int>> clusters = table.clusters;
  if (table.status == TableTopStatus::kNoPlane) {
    clusters.assign(1, {});
    for (Eigen::Index i = 0; i < cloud.size(); ++i) {
      if (cloud.valid(i)) clusters[0].push_back(static_cast<int>(i));
    }
    if (clusters[0].empty()) clusters.clear();
  }

  DetectorOptions dopt;
  dopt.scene.viewpoint = viewpoint;
  const Detector detector(models, dopt);
  DetectorWorkspace ws;
  nlohmann::json out;
  out["cloud"] = opt.cloud;
  out["units"] = units;
  out["points"] = cloud.size();
  out["models"] = nlohmann::json::array();
  for (const auto& m : models) out["models"].push_back(m->name());
  out["table"] = {{"status", ToString(table.status)}};
  if (table.status != TableTopStatus::kNoPlane) {
    out["table"]["normal"] = {table.normal.x(), table.normal.y(), table.normal.z()};
    out["table"]["offset"] = table.offset;
  }
  if (!opt.json) {
    std::printf("%s: %lld points, units %s; models:", opt.cloud.c_str(), static_cast<long long>(cloud.size()),
                units.c_str());
    for (const auto& m : models) std::printf(" %s", m->name().c_str());
    std::printf("\n");
    if (table.status == TableTopStatus::kNoPlane) {
      std::printf("no table: the whole cloud is one cluster\n");
    } else {
      std::printf("table: normal (%.3f, %.3f, %.3f), offset %.3f m, %zu cluster(s)%s\n", table.normal.x(),
                  table.normal.y(), table.normal.z(), table.offset, clusters.size(),
                  table.status == TableTopStatus::kEmptyScene ? " (empty scene)" : "");
    }
  }
  out["clusters"] = nlohmann::json::array();
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    const DetectionResult r = detector.Detect(cloud, &clusters[c], ws);
    nlohmann::json jc = {{"index", c},
                         {"points", clusters[c].size()},
                         {"scene_surflets", r.scene.kept_points},
                         {"detection_ms", r.timings.detection_ms()},
                         {"prepare_ms", r.timings.prepare_ms}};
    if (r.detections.empty()) {
      jc["detection"] = nullptr;
      if (!opt.json) std::printf("cluster %zu (%zu points): no object recognised\n", c, clusters[c].size());
    } else {
      const Detection& d = r.detections[0];
      jc["detection"] = {{"object", d.object}, {"score", d.score}, {"fitness", d.fitness},
                         {"coverage", d.coverage}, {"refined", d.refined}, {"X_SO", PoseJson(d.X_SO)}};
      if (!opt.json) {
        const Eigen::Vector3d t = d.X_SO.translation();
        const Eigen::Vector3d z = d.X_SO.linear().col(2);
        const Eigen::Quaterniond q(d.X_SO.linear());
        std::printf(
            "cluster %zu (%zu points): %-12s score %.2f  position (%.4f, %.4f, %.4f) m  axis (%.3f, %.3f, %.3f)  "
            "q_wxyz (%.4f, %.4f, %.4f, %.4f)  %.1f ms\n",
            c, clusters[c].size(), d.object.c_str(), d.score, t.x(), t.y(), t.z(), z.x(), z.y(), z.z(), q.w(),
            q.x(), q.y(), q.z(), r.timings.prepare_ms + r.timings.detection_ms());
      }
    }
    out["clusters"].push_back(jc);
  }
  if (opt.json) std::printf("%s\n", out.dump(2).c_str());
  return 0;
}

const Registrar kReg("detect", TopLevelDescription("detect"),
                     [](CLI::App& app) -> RunFn {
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
