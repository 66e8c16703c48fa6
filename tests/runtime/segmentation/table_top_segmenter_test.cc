#include "runtime/segmentation/table_top_segmenter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>

#include "runtime/common/error.h"
#include "runtime/segmentation/organised_clusters.h"
#include "sim/camera/sim_camera.h"
#include "sim/scene/camera_placement.h"
#include "tests/testing/ppf_test_shapes.h"

namespace kg {
namespace {

// Objects on the default table, seen by the default (noisy) simulated Xtion.
struct Rendered {
  PointCloud cloud;
  std::vector<int> labels;
  Eigen::Vector3f up_C;  // table normal in the camera frame
};

Rendered Render(const std::vector<Eigen::Vector2d>& spots, bool table = true, double noise = 1.0) {
  Scene scene;
  scene.X_WC = DefaultCameraPose(scene.table, scene.X_WB);
  for (std::size_t k = 0; k < spots.size(); ++k) {
    SceneObject o;
    o.name = "frustum" + std::to_string(k);
    o.geometry.mesh = testing::MakeFrustum(0.03, 0.042, 0.10);
    o.X_WO = Translation(Eigen::Vector3d(spots[k].x(), spots[k].y(), scene.table.height));
    scene.objects.push_back(o);
  }
  SimCameraOptions opt;
  opt.render_table = table;
  opt.noise.axial_scale = noise;
  opt.noise.lateral_sigma_px *= noise;
  SimCamera camera(scene, opt);
  Rendered r;
  camera.CaptureLabelled(r.cloud, r.labels);
  r.up_C = (scene.X_WC.linear().transpose() * Eigen::Vector3d::UnitZ()).cast<float>();
  return r;
}

TEST(TableTopSegmenter, FindsTheTableAndOneClusterPerObject) {
  const Scene defaults;
  const Eigen::Vector2d c = defaults.table.centre;
  const Rendered r = Render({c + Eigen::Vector2d(-0.1, -0.12), c + Eigen::Vector2d(-0.05, 0.12)});
  const TableTopResult t = SegmentTableTop(r.cloud);
  ASSERT_EQ(t.status, TableTopStatus::kOk);
  EXPECT_GT(t.normal.dot(r.up_C), 0.999f);  // table "up", towards the camera
  ASSERT_EQ(t.clusters.size(), 2u);
  std::map<int, int> owner;
  for (const auto& cluster : t.clusters) {
    std::map<int, int> votes;
    for (int i : cluster) ++votes[r.labels[i]];
    const auto best =
        std::max_element(votes.begin(), votes.end(),
                         [](const auto& a, const auto& b) { return a.second < b.second; });
    EXPECT_GE(best->first, 0);                                         // an object, not the table
    EXPECT_GT(best->second, static_cast<int>(0.97 * cluster.size()));  // and only that object
    const int pixels = static_cast<int>(std::count(r.labels.begin(), r.labels.end(), best->first));
    EXPECT_GT(static_cast<int>(cluster.size()), pixels * 8 / 10);  // most of it
    ++owner[best->first];
  }
  EXPECT_EQ(owner.size(), 2u);
}

// At 3x the Xtion's depth noise the table points rise well above a fixed
// 6 mm: the measured noise keeps them out of the objects' clusters.
TEST(TableTopSegmenter, MeasuredTableNoiseKeepsNoisyTablePointsOut) {
  const Scene defaults;
  const Eigen::Vector2d c = defaults.table.centre;
  const Rendered r =
      Render({c + Eigen::Vector2d(-0.1, -0.12), c + Eigen::Vector2d(-0.05, 0.12)}, true, 3.0);
  const TableTopResult t = SegmentTableTop(r.cloud);
  ASSERT_EQ(t.status, TableTopStatus::kOk);
  // The Xtion model's axial sigma at 1 m is 1.9 mm (x 3), more at grazing incidence.
  const float sigma_1m = t.noise_c0 + t.noise_c2;
  EXPECT_GT(sigma_1m, 0.004f);
  EXPECT_LT(sigma_1m, 0.02f);
  ASSERT_EQ(t.clusters.size(), 2u);
  for (const auto& cluster : t.clusters) {
    int table = 0;
    for (int i : cluster) table += r.labels[i] < 0 ? 1 : 0;
    EXPECT_LT(table, static_cast<int>(0.05 * cluster.size()));
  }
}

// An unorganised cloud seen from above: a 60 cm table, a 4 x 4 x 8 cm box
// standing on it, a handle-like blob 2 cm beside the box that does not
// reach the table, and a small blob floating far from both.
// An unorganised cloud of boxes of points on a 0.6 m square table at z = 0.
struct BoxCloud {
  std::vector<Eigen::Vector3f> pts;
  BoxCloud() {
    for (float x = -0.3f; x <= 0.3f; x += 0.004f) {
      for (float y = -0.3f; y <= 0.3f; y += 0.004f) pts.emplace_back(x, y, 0.0f);
    }
  }
  // Adds a grid of points filling [lo, hi]; returns the index of its first point.
  std::size_t Box(Eigen::Vector3f lo, Eigen::Vector3f hi, float step) {
    const std::size_t start = pts.size();
    for (float x = lo.x(); x <= hi.x(); x += step) {
      for (float y = lo.y(); y <= hi.y(); y += step) {
        for (float z = lo.z(); z <= hi.z(); z += step) pts.emplace_back(x, y, z);
      }
    }
    return start;
  }
  PointCloud Cloud() const {
    PointCloud cloud;
    cloud.points.resize(3, static_cast<Eigen::Index>(pts.size()));
    for (std::size_t k = 0; k < pts.size(); ++k) cloud.points.col(k) = pts[k];
    cloud.width = static_cast<int>(pts.size());
    return cloud;
  }
};

TEST(TableTopSegmenter, MergesFragmentsAndDropsStrayBlobs) {
  BoxCloud scene;
  const std::size_t body_start = scene.Box({0.0f, 0.0f, 0.002f}, {0.04f, 0.04f, 0.08f}, 0.004f);
  const std::size_t handle_start =
      scene.Box({0.06f, 0.015f, 0.03f}, {0.07f, 0.025f, 0.06f}, 0.003f);
  const std::size_t blob_start =
      scene.Box({-0.2f, -0.2f, 0.15f}, {-0.19f, -0.19f, 0.16f}, 0.0025f);  // about 100 points
  const PointCloud cloud = scene.Cloud();
  TableTopOptions options;
  options.viewpoint = Eigen::Vector3f(0, 0, 1);
  options.min_cluster_points = 20;
  const TableTopResult t = SegmentTableTop(cloud, options);
  ASSERT_EQ(t.status, TableTopStatus::kOk);
  ASSERT_EQ(t.clusters.size(), 1u);
  const std::vector<int>& c = t.clusters[0];
  const auto has = [&](std::size_t i) {
    return std::binary_search(c.begin(), c.end(), static_cast<int>(i));
  };
  EXPECT_TRUE(has(handle_start));
  EXPECT_TRUE(has(body_start + 105));  // a point 2.2 cm up the box
  EXPECT_FALSE(has(blob_start));
  options.fragment_distance = 0.01;  // the handle too far: kept apart (larger than a blob)
  options.blob_points = 150;         // the handle has about 170 points
  EXPECT_EQ(SegmentTableTop(cloud, options).clusters.size(), 2u);
}

// A wine glass whose stem has no returns: the bowl floats 6 cm over the
// foot, too far to join it by distance, but over its footprint, so it joins
// it; a stray blob over the foot (fewer than blob_points) is still dropped.
TEST(TableTopSegmenter, MergesAFragmentFloatingOverAStandingCluster) {
  BoxCloud scene;
  scene.Box({0.0f, 0.0f, 0.002f}, {0.06f, 0.06f, 0.014f}, 0.004f);  // the foot
  const std::size_t bowl_start =
      scene.Box({0.005f, 0.005f, 0.075f}, {0.055f, 0.055f, 0.12f}, 0.005f);
  const std::size_t blob_start =
      scene.Box({0.02f, 0.02f, 0.2f}, {0.03f, 0.03f, 0.21f}, 0.0025f);  // about 100 points
  const PointCloud cloud = scene.Cloud();
  TableTopOptions options;
  options.viewpoint = Eigen::Vector3f(0, 0, 1);
  options.min_cluster_points = 20;
  const TableTopResult t = SegmentTableTop(cloud, options);
  ASSERT_EQ(t.status, TableTopStatus::kOk);
  ASSERT_EQ(t.clusters.size(), 1u);
  const std::vector<int>& c = t.clusters[0];
  const auto has = [&](std::size_t i) {
    return std::binary_search(c.begin(), c.end(), static_cast<int>(i));
  };
  EXPECT_TRUE(has(bowl_start - 1));  // the foot's top corner
  EXPECT_TRUE(has(bowl_start));
  EXPECT_FALSE(has(blob_start));
}

// Image-space clustering bridges missing returns inside an object and
// keeps apart objects that only a strip of table pixels separates.
TEST(OrganisedClusters, BridgesHolesButNotTableStrips) {
  PointCloud cloud;
  cloud.width = 40, cloud.height = 10;
  cloud.points.resize(3, 400);
  for (int v = 0; v < 10; ++v) {
    for (int u = 0; u < 40; ++u)
      cloud.points.col(v * 40 + u) = Eigen::Vector3f(0.002f * u, 0.002f * v, 1.0f);
  }
  std::vector<int> chosen;
  for (int i = 0; i < 400; ++i) {
    const int u = i % 40;
    if (u == 5 || u == 6)
      cloud.points.col(i).setConstant(std::nanf(""));  // a hole
    else if (u != 20)
      chosen.push_back(i);  // column 20 is table
  }
  OrganisedClusterOptions options;
  options.min_points = 10;
  OrganisedClusterWorkspace ws;
  const auto clusters = OrganisedEuclideanClusters(cloud, chosen, options, ws);
  ASSERT_EQ(clusters.size(), 2u);
  EXPECT_EQ(clusters[0].size(), 180u);  // columns 0-19 but the hole
  EXPECT_EQ(clusters[1].size(), 190u);  // columns 21-39
  options.max_gap = 1;                  // the hole is 2 pixels wide
  EXPECT_EQ(OrganisedEuclideanClusters(cloud, chosen, options, ws).size(), 3u);
}

// The organised fast path (image-space links) against the k-d tree over
// the same points given as an unorganised cloud.
TEST(TableTopSegmenter, OrganisedAndUnorganisedCloudsGiveTheSameClusters) {
  const Scene defaults;
  const Eigen::Vector2d c = defaults.table.centre;
  const Rendered r = Render({c + Eigen::Vector2d(-0.1, -0.12), c + Eigen::Vector2d(0.0, 0.1)});
  std::vector<int> valid;
  for (Eigen::Index i = 0; i < r.cloud.size(); ++i) {
    if (r.cloud.valid(i)) valid.push_back(static_cast<int>(i));
  }
  const PointCloud flat = ExtractPoints(r.cloud, valid);
  ASSERT_FALSE(flat.organised());
  const TableTopResult a = SegmentTableTop(r.cloud);
  const TableTopResult b = SegmentTableTop(flat);
  ASSERT_EQ(a.status, TableTopStatus::kOk);
  ASSERT_EQ(b.status, TableTopStatus::kOk);
  EXPECT_EQ(a.plane_inliers, b.plane_inliers);
  ASSERT_EQ(a.clusters.size(), b.clusters.size());
  // Image-space links see only surface neighbours: a few edge pixels that
  // the 3-D search links across the image differ, no more.
  for (std::size_t k = 0; k < a.clusters.size(); ++k) {
    std::vector<int> mapped, common;
    for (int i : b.clusters[k]) mapped.push_back(valid[i]);
    std::sort(mapped.begin(), mapped.end());
    std::set_intersection(a.clusters[k].begin(), a.clusters[k].end(), mapped.begin(), mapped.end(),
                          std::back_inserter(common));
    EXPECT_GT(common.size(), 0.98 * std::max(a.clusters[k].size(), mapped.size()))
        << "cluster " << k;
  }
}

// A segmenter reused over frames gives what a fresh one gives on each.
TEST(TableTopSegmenter, ReuseAcrossFramesChangesNothing) {
  const Scene defaults;
  const Eigen::Vector2d c = defaults.table.centre;
  const Rendered two = Render({c + Eigen::Vector2d(-0.1, -0.12), c + Eigen::Vector2d(-0.05, 0.12)});
  const Rendered none = Render({});
  TableTopSegmenter segmenter;
  for (const Rendered* frame : {&two, &none, &two}) {
    const TableTopResult reused = segmenter.Segment(frame->cloud);
    const TableTopResult fresh = SegmentTableTop(frame->cloud);
    EXPECT_EQ(reused.status, fresh.status);
    EXPECT_EQ(reused.plane_inliers, fresh.plane_inliers);
    EXPECT_EQ(reused.clusters, fresh.clusters);
  }
}

// Reserve (startup allocation) changes no result, whether it covers the
// frame or not, on organised and unorganised clouds.
TEST(TableTopSegmenter, ReservingBuffersChangesNothing) {
  const Scene defaults;
  const Rendered two = Render({defaults.table.centre + Eigen::Vector2d(-0.1, -0.12),
                               defaults.table.centre + Eigen::Vector2d(-0.05, 0.12)});
  PointCloud unorganised = two.cloud;
  unorganised.width = unorganised.height = 0;
  const PointCloud* clouds[] = {&two.cloud, &unorganised};
  for (const int reserved : {static_cast<int>(two.cloud.size()), 1000}) {
    TableTopSegmenter segmenter;
    segmenter.Reserve(reserved);
    segmenter.Reserve(reserved / 2);  // smaller: nothing to do
    for (const PointCloud* cloud : clouds) {
      const TableTopResult reused = segmenter.Segment(*cloud);
      const TableTopResult fresh = SegmentTableTop(*cloud);
      EXPECT_EQ(reused.status, TableTopStatus::kOk);
      EXPECT_EQ(reused.plane_inliers, fresh.plane_inliers);
      EXPECT_EQ(reused.clusters, fresh.clusters);
    }
  }
}

TEST(TableTopSegmenter, ReportsAnEmptyTableAndAMissingTable) {
  const TableTopResult empty = SegmentTableTop(Render({}).cloud);
  EXPECT_EQ(empty.status, TableTopStatus::kEmptyScene);
  EXPECT_TRUE(empty.clusters.empty());
  EXPECT_GT(empty.plane_inliers, 10000);

  const Scene defaults;
  const TableTopResult object_only = SegmentTableTop(Render({defaults.table.centre}, false).cloud);
  EXPECT_EQ(object_only.status, TableTopStatus::kNoPlane);

  PointCloud nan;
  nan.width = 64;
  nan.height = 48;
  nan.points = Eigen::Matrix3Xf::Constant(3, 64 * 48, std::nanf(""));
  const TableTopResult none = SegmentTableTop(nan);
  EXPECT_EQ(none.status, TableTopStatus::kEmptyScene);
  EXPECT_EQ(none.valid_points, 0);
}

TEST(TableTopSegmenter, RejectsBadArguments) {
  TableTopOptions o;
  o.max_height = o.min_height;
  EXPECT_THROW(SegmentTableTop(PointCloud{}, o), ArgumentError);
  PointCloud c;
  c.width = 10;
  c.height = 10;
  c.points = Eigen::Matrix3Xf::Zero(3, 50);
  EXPECT_THROW(SegmentTableTop(c), ArgumentError);
  EXPECT_THROW(ExtractPoints(c, {50}), ArgumentError);
  EXPECT_EQ(ExtractPoints(c, {1, 2, 3}).size(), 3);
  TableTopSegmenter segmenter;
  EXPECT_THROW(segmenter.Reserve(-1), ArgumentError);
}

}  // namespace
}  // namespace kg
