#include "sim/camera/sim_camera.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "runtime/common/error.h"
#include "sim/scene/table_mesh.h"

namespace kg {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A scene with a large table (top at z = 0.75) and the camera `distance`
// metres above the top, looking straight down.
Scene PlaneScene(double distance) {
  Scene scene;
  scene.table.height = 0.75;
  scene.table.centre = Eigen::Vector2d(0, 0);
  scene.table.size = Eigen::Vector2d(10, 10);
  Eigen::Matrix3d R;
  R.col(0) = Eigen::Vector3d::UnitX();
  R.col(1) = -Eigen::Vector3d::UnitY();
  R.col(2) = -Eigen::Vector3d::UnitZ();
  scene.X_WC = MakePose(R, Eigen::Vector3d(0, 0, 0.75 + distance));
  scene.seed = 11;
  return scene;
}

// A box object from z = 0 to `h`, side `s` (object frame).
SceneObject BoxObject(double s, double h, const Eigen::Vector3d& p_WO) {
  Table t;
  t.height = h;
  t.thickness = h;
  t.centre = Eigen::Vector2d::Zero();
  t.size = Eigen::Vector2d(s, s);
  SceneObject o;
  o.name = "box";
  o.geometry.mesh = TableMesh(t);
  o.X_WO = Translation(p_WO);
  return o;
}

SimCameraOptions NoiseOff() {
  SimCameraOptions o;
  o.noise.enabled = false;
  return o;
}

// Incidence angle of pixel (u, v) on a plane facing the camera.
double FrontalIncidence(const CameraIntrinsics& k, int u, int v) {
  return std::acos(1.0 / k.Ray(u, v).norm());
}

class PlaneDistanceTest : public ::testing::TestWithParam<double> {};

TEST_P(PlaneDistanceTest, ExactDepthWithNoiseOff) {
  const double d = GetParam();
  SimCamera camera(PlaneScene(d), NoiseOff());
  PointCloud cloud;
  camera.Capture(cloud);
  const CameraIntrinsics& k = camera.intrinsics();
  ASSERT_EQ(cloud.width, 640);
  ASSERT_EQ(cloud.height, 480);
  ASSERT_EQ(cloud.size(), 640 * 480);
  EXPECT_EQ(CountValid(cloud), cloud.size());
  EXPECT_EQ(camera.last_capture().valid_points, cloud.size());
  EXPECT_GT(camera.last_capture().cpu_ms, 0);
  EXPECT_GT(camera.last_capture().ray_cast_ms, 0);
  for (int v = 0; v < k.height; v += 7) {
    for (int u = 0; u < k.width; u += 5) {
      const Eigen::Vector3f p = cloud.points.col(v * k.width + u);
      ASSERT_NEAR(p.z(), d, 2e-6 * d) << u << "," << v;
      const Eigen::Vector3d p_expected = d * k.Ray(u, v);
      ASSERT_NEAR(p.x(), p_expected.x(), 1e-5);
      ASSERT_NEAR(p.y(), p_expected.y(), 1e-5);
      // Back in the world, the point lies on the table top.
      EXPECT_NEAR((camera.pose() * p.cast<double>()).z(), 0.75, 1e-5);
    }
  }
}

TEST_P(PlaneDistanceTest, AxialNoiseHasTheStatedSigma) {
  const double d = GetParam();
  SimCameraOptions options;
  options.noise.lateral_sigma_px = 0;
  options.noise.quantise = false;
  SimCamera camera(PlaneScene(d), options);
  PointCloud cloud;
  camera.Capture(cloud);
  const CameraIntrinsics& k = camera.intrinsics();
  // Residuals normalised by the stated sigma_z(z, theta) are standard normal.
  double sum = 0, sum2 = 0, within1 = 0;
  const double n = static_cast<double>(cloud.size());
  ASSERT_EQ(CountValid(cloud), cloud.size());
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const double r =
          (cloud.points(2, v * k.width + u) - d) / AxialSigma(d, FrontalIncidence(k, u, v));
      sum += r;
      sum2 += r * r;
      within1 += std::abs(r) < 1 ? 1 : 0;
    }
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0, 4 / std::sqrt(n));
  EXPECT_NEAR(sd, 1, 0.01);
  EXPECT_NEAR(within1 / n, 0.6827, 0.005);
}

TEST_P(PlaneDistanceTest, QuantisedDepthsLieOnTheDisparityLattice) {
  const double d = GetParam();
  SimCameraOptions options;
  options.noise.lateral_sigma_px = 0;
  options.noise.axial_scale = 0;
  SimCamera camera(PlaneScene(d), options);
  PointCloud cloud;
  camera.Capture(cloud);
  const double fb = camera.intrinsics().fx * options.noise.baseline_m;
  const double step = d * d / fb * options.noise.subpixel;
  for (Eigen::Index i = 0; i < cloud.size(); i += 13) {
    const double z = cloud.points(2, i);
    const double steps = fb / (z * options.noise.subpixel);
    ASSERT_NEAR(steps, std::round(steps), 1e-3);
    ASSERT_LE(std::abs(z - d), 0.51 * step);
  }
}

TEST_P(PlaneDistanceTest, FullNoiseVarianceIsAxialPlusQuantisation) {
  const double d = GetParam();
  SimCamera camera(PlaneScene(d));  // default noise: lateral, axial and quantisation
  PointCloud cloud;
  camera.Capture(cloud);
  const CameraIntrinsics& k = camera.intrinsics();
  const double step = d * d / (k.fx * 0.075) * 0.125;
  double sum = 0, sum2 = 0, expected_var = 0;
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const double e = cloud.points(2, v * k.width + u) - d;
      sum += e;
      sum2 += e * e;
      const double s = AxialSigma(d, FrontalIncidence(k, u, v));
      expected_var += s * s + step * step / 12;  // Sheppard: quantisation adds step^2 / 12
    }
  }
  const double n = static_cast<double>(cloud.size());
  EXPECT_NEAR(sum / n, 0, 0.05 * std::sqrt(expected_var / n));
  EXPECT_NEAR(std::sqrt(sum2 / expected_var), 1, 0.02);
}

INSTANTIATE_TEST_SUITE_P(Distances, PlaneDistanceTest, ::testing::Values(0.8, 1.0, 2.0));

TEST(SimCameraTest, NoReturnsAtGrazingAnglesOrOutOfRange) {
  // Camera 0.3 m above a 20 m table, pitched 20 deg down from horizontal: the
  // top rows see the table at grazing angles and beyond 3.5 m.
  Scene scene = PlaneScene(1.0);
  scene.table.size = Eigen::Vector2d(20, 20);
  const double pitch = 20 * kPi / 180;
  const Eigen::Vector3d z(std::cos(pitch), 0, -std::sin(pitch));
  const Eigen::Vector3d y(-std::sin(pitch), 0, -std::cos(pitch));
  Eigen::Matrix3d R;
  R.col(0) = y.cross(z);
  R.col(1) = y;
  R.col(2) = z;
  scene.X_WC = MakePose(R, Eigen::Vector3d(0, 0, 0.75 + 0.3));
  SimCameraOptions options = NoiseOff();
  SimCamera camera(scene, options);
  PointCloud cloud;
  camera.Capture(cloud);
  const CameraIntrinsics& k = camera.intrinsics();
  const double cos_max = std::cos(options.max_incidence_deg * kPi / 180);
  int checked = 0, expected_valid = 0, grazing = 0, far = 0;
  for (int v = 0; v < k.height; v += 3) {
    for (int u = 0; u < k.width; u += 3) {
      const Eigen::Vector3d d_C = k.Ray(u, v);
      const Eigen::Vector3d d_W = R * d_C;
      const bool valid = cloud.valid(v * k.width + u);
      if (d_W.z() >= 0) {
        EXPECT_FALSE(valid) << "above the horizon " << u << "," << v;
        continue;
      }
      const double depth = 0.3 / -d_W.z();  // unit-z direction: t is the depth
      const double cos_inc = -d_W.z() / d_W.norm();
      if (std::abs(cos_inc - cos_max) < 2e-3 || std::abs(depth - 3.5) < 1e-2) continue;
      const bool expect = cos_inc >= cos_max && depth >= 0.5 && depth <= 3.5;
      ++checked;
      expected_valid += expect;
      grazing += cos_inc < cos_max;
      far += depth > 3.5;
      ASSERT_EQ(valid, expect) << u << "," << v << " depth " << depth << " cos " << cos_inc;
      if (expect) {
        EXPECT_NEAR(cloud.points(2, v * k.width + u), depth, 1e-5 * depth);
      }
    }
  }
  EXPECT_GT(expected_valid, checked / 10);
  EXPECT_GT(grazing, checked / 10);
  EXPECT_GT(far, 0);
}

TEST(SimCameraTest, NothingNearerThanMinimumDepth) {
  SimCamera camera(PlaneScene(0.45), NoiseOff());
  PointCloud cloud;
  camera.Capture(cloud);
  EXPECT_EQ(CountValid(cloud), 0);
}

TEST(SimCameraTest, LabelsAndObjectPoses) {
  Scene scene = PlaneScene(1.0);
  scene.objects.push_back(BoxObject(0.1, 0.1, Eigen::Vector3d(0, 0, 0.75)));
  SimCamera camera(scene, NoiseOff());
  PointCloud cloud;
  std::vector<int> labels;
  auto object_centroid_W = [&] {
    camera.CaptureLabelled(cloud, labels);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int n = 0;
    for (Eigen::Index i = 0; i < cloud.size(); ++i) {
      if (labels[i] != 0) continue;
      EXPECT_TRUE(cloud.valid(i));
      sum += camera.pose() * cloud.points.col(i).cast<double>();
      ++n;
    }
    EXPECT_GT(n, 1000);
    return Eigen::Vector3d(sum / std::max(n, 1));
  };
  const Eigen::Vector3d before = object_centroid_W();
  // The box top is 0.9 m away; seen from above only its top face is visible.
  EXPECT_NEAR(before.z(), 0.85, 1e-4);
  EXPECT_NEAR(before.head<2>().norm(), 0, 2e-3);
  for (Eigen::Index i = 0; i < cloud.size(); ++i) {
    if (labels[i] == SimCamera::kTableLabel) {
      EXPECT_NEAR(cloud.points(2, i), 1.0, 1e-5);
    }
  }
  camera.SetObjectPose(
      0, MakePose(AxisAngle(Eigen::Vector3d::UnitZ(), 0.3), Eigen::Vector3d(0.2, -0.1, 0.75)));
  const Eigen::Vector3d after = object_centroid_W();
  EXPECT_NEAR(after.x(), 0.2, 3e-3);
  EXPECT_NEAR(after.y(), -0.1, 3e-3);
  EXPECT_THROW(camera.SetObjectPose(1, Pose::Identity()), ArgumentError);
}

TEST(SimCameraTest, LateralNoiseRaggsOnlyTheEdges) {
  Scene scene = PlaneScene(1.0);
  scene.objects.push_back(BoxObject(0.2, 0.1, Eigen::Vector3d(0, 0, 0.75)));
  PointCloud cloud;
  std::vector<int> exact, noisy;
  SimCamera(scene, NoiseOff()).CaptureLabelled(cloud, exact);
  SimCameraOptions options;
  options.noise.axial_scale = 0;
  options.noise.quantise = false;
  SimCamera(scene, options).CaptureLabelled(cloud, noisy);
  const int w = 640, h = 480;
  auto near_edge = [&](int u, int v) {
    for (int dv = -4; dv <= 4; ++dv) {
      for (int du = -4; du <= 4; ++du) {
        const int uu = std::clamp(u + du, 0, w - 1), vv = std::clamp(v + dv, 0, h - 1);
        if (exact[vv * w + uu] != exact[v * w + u]) return true;
      }
    }
    return false;
  };
  int flipped = 0;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      if (noisy[v * w + u] == exact[v * w + u]) continue;
      ++flipped;
      EXPECT_TRUE(near_edge(u, v)) << u << "," << v;
    }
  }
  // The box outline is about 4 x 0.2 m * 570 px/m / 0.9 m ~ 500 px long.
  EXPECT_GT(flipped, 100);
}

TEST(SimCameraTest, SeededAndIndependentOfThreads) {
  const Scene scene = PlaneScene(1.2);
  PointCloud a, b, c;
  SimCamera one(scene);
  one.Capture(a);
  SimCameraOptions two_threads;
  two_threads.threads = 2;
  SimCamera two(scene, two_threads);
  two.Capture(b);
  EXPECT_TRUE(a.points.cwiseEqual(b.points).all());
  two.Capture(c);  // the next frame has fresh noise
  EXPECT_FALSE(a.points.cwiseEqual(c.points).all());
  EXPECT_EQ(two.last_capture().frame_index, 1);
  two.Reseed(scene.seed);
  two.Capture(c);
  EXPECT_TRUE(a.points.cwiseEqual(c.points).all());
  Scene other = scene;
  other.seed = scene.seed + 1;
  SimCamera(other).Capture(c);
  EXPECT_FALSE(a.points.cwiseEqual(c.points).all());
}

TEST(SimCameraTest, FrameRateSpacesCaptures) {
  SimCameraOptions options = NoiseOff();
  options.frame_rate_hz = 10;
  SimCamera camera(PlaneScene(1.0), options);
  PointCloud cloud;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < 3; ++i) camera.Capture(cloud);
  // Frames 1 and 2 start no earlier than 100 ms after the previous one.
  using Ms = std::chrono::duration<double, std::milli>;
  EXPECT_GE(Ms(std::chrono::steady_clock::now() - start).count(), 200.0);
  EXPECT_GE(camera.last_capture().waited_ms, 0);
  EXPECT_EQ(camera.last_capture().frame_index, 2);
}

TEST(SimCameraTest, RejectsBadOptionsAndMissingMeshes) {
  SimCameraOptions options;
  options.max_incidence_deg = 95;
  std::string why;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("max_incidence_deg"), std::string::npos);
  EXPECT_THROW(SimCamera(PlaneScene(1.0), options), ArgumentError);
  Scene scene = PlaneScene(1.0);
  scene.objects.push_back(SceneObject{});
  scene.objects.back().name = "mug";
  try {
    SimCamera camera(scene);
    FAIL() << "expected an ArgumentError";
  } catch (const ArgumentError& e) {
    EXPECT_NE(std::string(e.what()).find("mug"), std::string::npos);
  }
}

}  // namespace
}  // namespace kg
