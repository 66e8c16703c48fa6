#include "bench/ppf/bench_scene.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include "runtime/common/error.h"
#include "sim/camera/sim_camera.h"
#include "sim/scene/random_scene.h"

namespace kg {

bool BenchSceneOptions::IsValid(std::string* error) const {
  std::ostringstream why;
  std::string sub;
  if (!(noise_level >= 0) || noise_level > 10)
    why << "noise_level must be in [0, 10], got " << noise_level;
  else if (!(max_occlusion >= 0) || max_occlusion >= 1)
    why << "max_occlusion must be in [0, 1), got " << max_occlusion;
  else if (resolution_scale < 1 || resolution_scale > 4)
    why << "resolution_scale must be in [1, 4], got " << resolution_scale;
  else if (!segmentation.IsValid(&sub))
    why << "segmentation: " << sub;
  if (why.tellp() == 0) return true;
  if (error) *error = why.str();
  return false;
}

BenchScene MakeBenchScene(const BenchObject& object, const BenchSceneOptions& options) {
  std::string why;
  KG_CHECK_ARG(options.IsValid(&why), "options: ", why);
  SceneObject o;
  o.name = object.name;
  o.geometry.mesh = object.mesh;
  o.symmetry = object.symmetry;
  RandomSceneOptions placement;
  placement.seed = options.seed;
  const Scene scene = GenerateRandomScene({o}, placement);

  SimCameraOptions camera_options;
  CameraIntrinsics& k = camera_options.intrinsics;
  const int scale = options.resolution_scale;
  k.width *= scale, k.height *= scale;
  k.fx *= scale, k.fy *= scale;
  k.cx = scale * (k.cx + 0.5) - 0.5, k.cy = scale * (k.cy + 0.5) - 0.5;
  if (options.noise_level > 0) {
    camera_options.noise.axial_scale = options.noise_level;
    camera_options.noise.lateral_sigma_px *= options.noise_level * scale;
  } else {
    camera_options.noise.enabled = false;
  }
  SimCamera camera(scene, camera_options);
  BenchScene out;
  std::vector<int> labels;
  camera.CaptureLabelled(out.cloud_C, labels);
  out.X_WC = scene.X_WC;
  out.X_CO = scene.X_WC.inverse() * scene.objects[0].X_WO;
  out.object_pixels = static_cast<int>(std::count(labels.begin(), labels.end(), 0));

  TableTopOptions seg = options.segmentation;
  seg.viewpoint = Eigen::Vector3f::Zero();
  const TableTopResult tt = SegmentTableTop(out.cloud_C, seg);
  out.status = tt.status;
  out.table_normal = tt.normal;
  out.table_offset = tt.offset;
  out.segmentation_ms = tt.plane_ms + tt.cluster_ms;
  // The cluster that holds most of the object's pixels.
  int best = -1, best_overlap = 0;
  for (std::size_t c = 0; c < tt.clusters.size(); ++c) {
    int overlap = 0;
    for (int i : tt.clusters[c]) overlap += labels[i] == 0 ? 1 : 0;
    if (overlap > best_overlap) {
      best_overlap = overlap;
      best = static_cast<int>(c);
    }
  }
  if (best < 0 || best_overlap < out.object_pixels / 2) return out;
  std::vector<int> cluster = tt.clusters[best];

  // Occlusion: cut the cluster's pixels beyond a line in a random image direction.
  std::mt19937 rng(options.seed * 2654435761u + 17u);
  out.occlusion = std::uniform_real_distribution<double>(0.0, options.max_occlusion)(rng);
  const double psi = std::uniform_real_distribution<double>(0.0, 2.0 * M_PI)(rng);
  const int width = out.cloud_C.width;
  std::vector<std::pair<double, int>> along;
  along.reserve(cluster.size());
  for (int i : cluster)
    along.emplace_back(std::cos(psi) * (i % width) + std::sin(psi) * (i / width), i);
  std::sort(along.begin(), along.end());
  const std::size_t keep =
      along.size() - static_cast<std::size_t>(std::floor(out.occlusion * along.size()));
  out.cluster.reserve(keep);
  for (std::size_t k = 0; k < keep; ++k) out.cluster.push_back(along[k].second);
  std::sort(out.cluster.begin(), out.cluster.end());
  return out;
}

}  // namespace kg
