#include "runtime/segmentation/organised_clusters.h"

#include <algorithm>

#include "runtime/common/error.h"

namespace kg {

namespace {

int Find(std::vector<int>& parent, int i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

void Unite(std::vector<int>& parent, int a, int b) {
  a = Find(parent, a);
  b = Find(parent, b);
  if (a == b) return;
  if (a < b)
    parent[b] = a;
  else
    parent[a] = b;
}

}  // namespace

std::vector<std::vector<int>> OrganisedEuclideanClusters(const PointCloud& cloud,
                                                         const std::vector<int>& chosen,
                                                         const OrganisedClusterOptions& options,
                                                         OrganisedClusterWorkspace& ws) {
  KG_CHECK_ARG(
      cloud.organised() && static_cast<Eigen::Index>(cloud.width) * cloud.height == cloud.size(),
      "OrganisedEuclideanClusters needs an organised cloud of width x height points");
  const int n = static_cast<int>(cloud.size());
  const int width = cloud.width, height = cloud.height;
  ws.parent.assign(n, -1);
  for (int i : chosen) {
    KG_CHECK_ARG(i >= 0 && i < n, "index ", i, " out of range [0, ", n, ")");
    ws.parent[i] = i;
  }
  const float tol2 = options.tolerance * options.tolerance;
  const int steps[4][2] = {{1, 0}, {-1, 1}, {0, 1}, {1, 1}};  // (du, dv)
  for (int i : chosen) {
    const int u = i % width, v = i / width;
    const auto p = cloud.points.col(i);
    const float r2 = (p - options.viewpoint).squaredNorm();
    const float noise = options.noise_k * (options.noise_c0 + options.noise_c2 * r2);
    const float link2 = std::max(tol2, noise * noise);
    for (const auto& s : steps) {
      int uu = u, vv = v;
      for (int k = 0; k <= options.max_gap; ++k) {
        uu += s[0], vv += s[1];
        if (uu < 0 || uu >= width || vv >= height) break;
        const int j = vv * width + uu;
        if (!cloud.valid(j)) continue;  // a missing return: look one pixel further
        if (ws.parent[j] >= 0 && (cloud.points.col(j) - p).squaredNorm() <= link2)
          Unite(ws.parent, i, j);
        break;
      }
    }
  }
  // Components in order of first appearance.
  ws.root_cluster.assign(n, -1);
  std::vector<std::vector<int>> all;
  for (int i : chosen) {
    const int r = Find(ws.parent, i);
    if (ws.root_cluster[r] < 0) {
      ws.root_cluster[r] = static_cast<int>(all.size());
      all.emplace_back();
    }
    all[ws.root_cluster[r]].push_back(i);
  }
  std::vector<std::vector<int>> out;
  for (std::vector<int>& c : all) {
    const int size = static_cast<int>(c.size());
    if (size < options.min_points || size > options.max_points) continue;
    std::sort(c.begin(), c.end());
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace kg
