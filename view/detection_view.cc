#include "view/detection_view.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdio>
#include <map>
#include <optional>

#include "runtime/bundle/bundle_reader.h"
#include "runtime/bundle/bundle_sections.h"
#include "runtime/bundle/mesh_section.h"
#include "runtime/common/error.h"
#include "runtime/perception/ppf_model_folder.h"

namespace kg::view {
namespace {

namespace fs = std::filesystem;

const Rgb kBackground{0.62, 0.62, 0.62};
const Rgb kTable{0.55, 0.45, 0.3};
const Rgb kUnknown{0.85, 0.05, 0.05};

std::string Fixed(double v, int digits) {
  char text[64];
  std::snprintf(text, sizeof(text), "%.*f", digits, v);
  return text;
}

// The object meshes of the folder's bundles that have a /collision section,
// by object name (the first file in name order wins, as the model folder).
std::map<std::string, TriangleMesh> ObjectMeshes(const fs::path& folder,
                                                 const std::vector<std::string>& wanted) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (entry.is_regular_file() && entry.path().extension() == ".h5") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  std::map<std::string, TriangleMesh> meshes;
  for (const fs::path& file : files) {
    const BundleReader reader(file);
    const std::string& name = reader.meta().name;
    if (meshes.count(name) || std::find(wanted.begin(), wanted.end(), name) == wanted.end() ||
        !reader.HasSection(kCollisionSection)) {
      continue;
    }
    meshes[name] = ReadCollisionGeometry(reader.Section(kCollisionSection)).mesh;
  }
  return meshes;
}

// Columns of `cloud` at `indices`, as doubles.
Eigen::Matrix3Xd Gather(const PointCloud& cloud, const std::vector<int>& indices) {
  Eigen::Matrix3Xd out(3, indices.size());
  for (std::size_t i = 0; i < indices.size(); ++i)
    out.col(i) = cloud.points.col(indices[i]).cast<double>();
  return out;
}

// The bounding box of points (3 x N, N > 0) in frame T (axes: the table's
// normal as z when there is one), as an OrientedBox in the cloud frame.
OrientedBox ClusterBox(const Eigen::Matrix3Xd& p, const std::optional<Eigen::Vector3d>& up) {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  if (up) {
    const Eigen::Vector3d z = up->normalized();
    Eigen::Vector3d x = std::abs(z.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    x = (x - x.dot(z) * z).normalized();
    R.col(0) = x;
    R.col(1) = z.cross(x);
    R.col(2) = z;
  }
  const Eigen::Matrix3Xd local = R.transpose() * p;
  const Eigen::Vector3d lo = local.rowwise().minCoeff(), hi = local.rowwise().maxCoeff();
  OrientedBox box;
  box.X_FB = MakePose(R, R * (0.5 * (lo + hi)));
  box.half_extents = 0.5 * (hi - lo);
  return box;
}

}  // namespace

bool DetectionViewOptions::IsValid(std::string* error) const {
  if (max_points < 1) {
    *error = "max_points must be >= 1, got " + std::to_string(max_points);
    return false;
  }
  return detection.IsValid(error);
}

DetectionView ViewDetection(const SensorSource& source, const fs::path& bundles,
                            const DetectionViewOptions& options) {
  std::string error;
  KG_CHECK_ARG(options.IsValid(&error), error);
  CloudDetectionOptions detection = options.detection;
  detection.source = source.name();
  CloudSegmentation scene = SegmentCloud(ReadSensorCloud(source), detection);
  const PointCloud cloud = scene.cloud;  // metres; DetectCloud takes the segmentation
  const PpfModelFolder folder = LoadPpfModelFolder(bundles);
  DetectionView out;
  for (const auto& m : folder.models) out.models.push_back(m->name());
  out.detection = DetectCloud(folder.models, std::move(scene), detection);
  const CloudDetection& r = out.detection;
  const bool has_table = r.table.status != TableTopStatus::kNoPlane;
  const std::optional<Eigen::Vector3d> up =
      has_table ? std::optional<Eigen::Vector3d>(r.table.normal.cast<double>()) : std::nullopt;

  ViewPage& page = out.page;
  page = ViewPage("kgrasp view: " + source.name());
  page.SetSubtitle("cloud frame, metres; points coloured by cluster (grey: table and the rest)");
  page.AddInfo("cloud", source.name() + " (" + std::to_string(r.points) + " points, units " +
                            std::string(ToString(r.units)) + ")");
  std::string models;
  for (const std::string& m : out.models) models += (models.empty() ? "" : ", ") + m;
  page.AddInfo("models", models);

  // Every valid point, strided down to max_points, coloured by its cluster.
  std::vector<int> cluster_of(cloud.size(), -1);
  for (std::size_t c = 0; c < r.clusters.size(); ++c) {
    for (const int i : r.clusters[c].indices) cluster_of[i] = static_cast<int>(c);
  }
  const Eigen::Index valid = CountValid(cloud);
  const Eigen::Index stride =
      std::max<Eigen::Index>(1, (valid + options.max_points - 1) / options.max_points);
  std::vector<Eigen::Index> drawn;
  Eigen::Index seen = 0;
  for (Eigen::Index i = 0; i < cloud.size(); ++i) {
    if (cloud.valid(i) && seen++ % stride == 0) drawn.push_back(i);
  }
  Eigen::Matrix3Xf p(3, drawn.size()), colors(3, drawn.size());
  for (std::size_t k = 0; k < drawn.size(); ++k) {
    p.col(k) = cloud.points.col(drawn[k]);
    const int c = cluster_of[drawn[k]];
    const bool unknown = c >= 0 && !r.clusters[c].interpretation.known;
    const Rgb rgb = c < 0 ? kBackground : unknown ? kUnknown : PaletteColor(c);
    colors.col(k) = Eigen::Vector3f(rgb.r, rgb.g, rgb.b);
  }
  out.points_drawn = static_cast<int>(drawn.size());
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();
  if (!drawn.empty()) {
    lo = p.rowwise().minCoeff().cast<double>();
    hi = p.rowwise().maxCoeff().cast<double>();
  }
  const double extent = std::max((hi - lo).norm(), 1e-3);
  page.BeginGroup("cloud (" + std::to_string(drawn.size()) + " of " + std::to_string(valid) +
                  " valid points)");
  page.AddPoints(p, colors, kBackground, 0.0015 * extent);

  Eigen::Vector3d centre = 0.5 * (lo + hi);
  if (!r.clusters.empty()) centre = Gather(cloud, r.clusters[0].indices).rowwise().mean();
  if (has_table) {
    const Eigen::Vector3d n = r.table.normal.cast<double>();
    const Eigen::Vector3d on_plane = centre - (n.dot(centre) + r.table.offset) * n;
    page.BeginGroup("table plane");
    page.AddPlane(n, on_plane, 0.8 * extent, kTable);
    page.AddInfo("table", "normal (" + Fixed(n.x(), 3) + ", " + Fixed(n.y(), 3) + ", " +
                              Fixed(n.z(), 3) + "), offset " + Fixed(r.table.offset, 3) + " m");
  } else {
    page.AddInfo("table", "none: the whole cloud is one cluster");
  }

  std::vector<std::string> wanted;
  for (const ClusterDetection& c : r.clusters) {
    if (c.interpretation.known) wanted.push_back(c.interpretation.object);
  }
  const std::map<std::string, TriangleMesh> meshes = ObjectMeshes(bundles, wanted);
  int known = 0, unknown = 0;
  page.BeginGroup("detections");
  for (std::size_t c = 0; c < r.clusters.size(); ++c) {
    const ClusterInterpretation& ci = r.clusters[c].interpretation;
    const Eigen::Matrix3Xd points = Gather(cloud, r.clusters[c].indices);
    const OrientedBox box = ClusterBox(points, up);
    const Eigen::Vector3d top =
        box.center() + (up ? *up : Eigen::Vector3d(0, -1, 0)) * (box.half_extents.z() + 0.01);
    const std::string score = ci.has_candidate ? Fixed(ci.verification.score, 2) : "-";
    if (ci.known) {
      ++known;
      const Rgb color = PaletteColor(static_cast<int>(c));
      const auto mesh = meshes.find(ci.object);
      if (mesh != meshes.end()) {
        page.AddMesh(mesh->second, ci.X_SO, color, 0.6);
      } else {
        const PpfModel& model = *folder.models[ci.model];
        const Eigen::Matrix3Xf p_S =
            (ci.X_SO.linear().cast<float>() * model.refine_points()).colwise() +
            ci.X_SO.translation().cast<float>();
        page.AddPoints(p_S, Eigen::Matrix3Xf(3, 0), color, 0.003 * model.diameter());
      }
      page.AddLabel(top, ci.object + " " + score, color);
    } else {
      ++unknown;
      page.AddBoxes({box}, Pose::Identity(), kUnknown);
      page.AddLabel(top,
                    "unknown" + (ci.has_candidate ? " (best " + ci.candidate + " " + score + ")"
                                                  : std::string(" (no pose proposed)")),
                    kUnknown);
    }
  }
  page.AddInfo("clusters", std::to_string(r.clusters.size()) + ": " + std::to_string(known) +
                               " known, " + std::to_string(unknown) + " unknown");
  page.AddInfo("timing", Fixed(r.segmentation_ms, 1) + " ms segmentation, " +
                             Fixed(r.detection_ms, 1) + " ms detection");
  if (has_table) {
    // As the sensor saw it: from the viewpoint, the table's normal up.
    page.SetCamera(detection.viewpoint.cast<double>(), centre, *up);
  }
  return out;
}

}  // namespace kg::view
