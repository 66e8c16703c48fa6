#include "sim/camera/sim_camera.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>

#include "runtime/common/cpu_clock.h"
#include "runtime/common/error.h"
#include "sim/scene/table_mesh.h"

namespace kg {
namespace {

constexpr double kPi = 3.14159265358979323846;

// SplitMix64 (Steele, Lea & Flood 2014): a small, fast 64-bit generator. One
// stream per image row, seeded from (seed, frame, row), makes a frame
// independent of how rows are split over threads.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t state) : state_(state) {}
  std::uint64_t operator()() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }

 private:
  std::uint64_t state_;
};

std::uint64_t RowSeed(unsigned seed, std::int64_t frame, int row) {
  SplitMix64 mix(static_cast<std::uint64_t>(seed) * 0x100000001B3ull ^
                 static_cast<std::uint64_t>(frame) << 20 ^ static_cast<std::uint64_t>(row));
  mix();
  return mix();
}

}  // namespace

bool SimCameraOptions::IsValid(std::string* error) const {
  auto fail = [error](const std::string& why) {
    if (error != nullptr) *error = why;
    return false;
  };
  const CameraIntrinsics& k = intrinsics;
  if (k.width <= 0 || k.height <= 0)
    return fail("SimCameraOptions.intrinsics: width and height must be > 0");
  if (!(k.fx > 0) || !(k.fy > 0)) return fail("SimCameraOptions.intrinsics: fx and fy must be > 0");
  if (!std::isfinite(k.cx) || !std::isfinite(k.cy))
    return fail("SimCameraOptions.intrinsics: cx, cy must be finite");
  if (!(min_depth_m > 0) || !(max_depth_m > min_depth_m)) {
    return fail("SimCameraOptions: need 0 < min_depth_m < max_depth_m");
  }
  if (!(max_incidence_deg > 0 && max_incidence_deg < 90)) {
    return fail("SimCameraOptions.max_incidence_deg must be in (0, 90)");
  }
  if (!(frame_rate_hz >= 0)) return fail("SimCameraOptions.frame_rate_hz must be >= 0");
  if (threads < 0) return fail("SimCameraOptions.threads must be >= 0");
  return noise.IsValid(error);
}

SimCamera::SimCamera(const Scene& scene, const SimCameraOptions& options)
    : options_(options), X_WC_(scene.X_WC), seed_(scene.seed) {
  std::string why;
  KG_CHECK_ARG(options_.IsValid(&why), why);
  const CameraIntrinsics& k = options_.intrinsics;
  ray_x_.resize(k.width);
  ray_y_.resize(k.height);
  for (int u = 0; u < k.width; ++u) ray_x_[u] = static_cast<float>(k.Ray(u, 0).x());
  for (int v = 0; v < k.height; ++v) ray_y_[v] = static_cast<float>(k.Ray(0, v).y());
  if (options_.render_table) {
    table_mesh_id_ = caster_.AddMesh(TableMesh(scene.table), Pose::Identity());
    label_of_mesh_.push_back(kTableLabel);
  }
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& o = scene.objects[i];
    KG_CHECK_ARG(!o.geometry.mesh.empty(), "object ", i, " ('", o.name,
                 "') has no mesh: load the scene's geometry from its bundles first");
    object_mesh_ids_.push_back(caster_.AddMesh(o.geometry.mesh, o.X_WO));
    label_of_mesh_.push_back(static_cast<int>(i));
  }
  caster_.Commit();
}

void SimCamera::SetObjectPose(int index, const Pose& X_WO) {
  KG_CHECK_ARG(index >= 0 && index < num_objects(), "object index ", index, " out of range [0, ",
               num_objects(), ")");
  caster_.SetPose(object_mesh_ids_[index], X_WO);
}

void SimCamera::Reseed(unsigned seed) {
  seed_ = seed;
  next_frame_ = 0;
}

void SimCamera::Capture(PointCloud& cloud_C) { CaptureLabelled(cloud_C, scratch_labels_); }

void SimCamera::CaptureLabelled(PointCloud& cloud_C, std::vector<int>& labels) {
  using Clock = std::chrono::steady_clock;
  info_ = CaptureInfo{};
  if (options_.frame_rate_hz > 0 && has_frame_time_) {
    const auto due =
        last_frame_time_ + std::chrono::duration_cast<Clock::duration>(
                               std::chrono::duration<double>(1.0 / options_.frame_rate_hz));
    const auto before = Clock::now();
    if (due > before) std::this_thread::sleep_until(due);
    info_.waited_ms = std::chrono::duration<double, std::milli>(Clock::now() - before).count();
  }
  const auto start = Clock::now();
  last_frame_time_ = start;
  has_frame_time_ = true;
  caster_.Commit();

  const CameraIntrinsics& k = options_.intrinsics;
  cloud_C.width = k.width;
  cloud_C.height = k.height;
  cloud_C.points.resize(3, static_cast<Eigen::Index>(k.width) * k.height);
  cloud_C.normals.resize(3, 0);
  labels.resize(static_cast<size_t>(k.width) * k.height);

  int threads = options_.threads;
  if (threads == 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = std::min(threads, k.height);
  info_.frame_index = next_frame_++;
  if (threads == 1) {
    info_.cpu_ms = RenderRows(0, 1, cloud_C, &labels);
  } else {
    std::vector<double> cpu_ms(threads, 0.0);
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) {
      pool.emplace_back([this, t, threads, &cloud_C, &labels, &cpu_ms] {
        cpu_ms[t] = RenderRows(t, threads, cloud_C, &labels);
      });
    }
    cpu_ms[0] = RenderRows(0, threads, cloud_C, &labels);
    for (std::thread& th : pool) th.join();
    for (double ms : cpu_ms) info_.cpu_ms += ms;
  }
  info_.ray_cast_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  info_.valid_points =
      std::count_if(labels.begin(), labels.end(), [](int l) { return l != kNoReturnLabel; });
}

double SimCamera::RenderRows(int first_row, int row_step, PointCloud& cloud_C,
                             std::vector<int>* labels) {
  const double cpu_start = ThreadCpuMs();
  const CameraIntrinsics& k = options_.intrinsics;
  const DepthNoiseOptions& noise = options_.noise;
  const bool lateral = noise.enabled && noise.lateral_sigma_px > 0;
  const bool axial = noise.enabled && noise.axial_scale > 0;
  const bool quantise = noise.enabled && noise.quantise;
  const float cos_max = static_cast<float>(std::cos(options_.max_incidence_deg * kPi / 180.0));
  const float min_z = static_cast<float>(options_.min_depth_m);
  const float max_z = static_cast<float>(options_.max_depth_m);
  const float axial_scale = static_cast<float>(noise.axial_scale);
  const double disparity_scale = DisparityScale(k.fx, noise);
  const float lateral_x = static_cast<float>(noise.lateral_sigma_px / k.fx);
  const float lateral_y = static_cast<float>(noise.lateral_sigma_px / k.fy);
  const Eigen::Matrix3f R_WC = X_WC_.linear().cast<float>();
  const Eigen::Vector3f p_WC = X_WC_.translation().cast<float>();
  const float nan = std::numeric_limits<float>::quiet_NaN();

  Eigen::Matrix3Xf dirs_W(3, k.width);
  std::vector<RayHit> hits(k.width);
  for (int v = first_row; v < k.height; v += row_step) {
    SplitMix64 rng(RowSeed(seed_, info_.frame_index, v));
    const float y = ray_y_[v];
    for (int u = 0; u < k.width; ++u) {
      Eigen::Vector3f d_C(ray_x_[u], y, 1.0f);
      if (lateral) {
        d_C.x() += lateral_x * gaussian_.FromBits(rng());
        d_C.y() += lateral_y * gaussian_.FromBits(rng());
      }
      dirs_W.col(u) = R_WC * d_C;
    }
    // Directions have unit z in the camera frame, so a hit's t is its depth z.
    caster_.CastFan(p_WC, dirs_W.data(), k.width, hits.data());
    float* out = cloud_C.points.data() + 3 * static_cast<Eigen::Index>(v) * k.width;
    int* label = labels->data() + static_cast<size_t>(v) * k.width;
    for (int u = 0; u < k.width; ++u, out += 3) {
      const RayHit& h = hits[u];
      float z = h.t;
      bool ok = h.hit();
      if (ok) {
        const float cos_incidence = std::abs(h.n_W.dot(dirs_W.col(u))) / dirs_W.col(u).norm();
        ok = cos_incidence >= cos_max;
        if (ok && axial) {
          const float theta = std::acos(std::min(1.0f, cos_incidence));
          z += axial_scale * static_cast<float>(AxialSigma(z, theta)) * gaussian_.FromBits(rng());
        }
      }
      if (ok && quantise) z = static_cast<float>(QuantiseDepth(z, disparity_scale));
      if (ok && z >= min_z && z <= max_z) {
        out[0] = z * ray_x_[u];
        out[1] = z * y;
        out[2] = z;
        label[u] = label_of_mesh_[h.mesh];
      } else {
        out[0] = out[1] = out[2] = nan;
        label[u] = kNoReturnLabel;
      }
    }
  }
  return ThreadCpuMs() - cpu_start;
}

}  // namespace kg
