#pragma once
// A static 3-D k-d tree over float points: nearest neighbour and radius
// queries, used for ICP correspondences, detection scores and scene normals.
// Queries allocate nothing (radius queries append to a caller's vector).

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace kg {

class KdTree3f {
 public:
  KdTree3f() = default;
  // Indexes the columns of `points` (3 x N, any frame; copied in tree order).
  explicit KdTree3f(const Eigen::Matrix3Xf& points, int leaf_size = 8);

  Eigen::Index size() const { return static_cast<Eigen::Index>(index_.size()); }
  bool empty() const { return index_.empty(); }

  // Index of the point nearest to `q` within sqrt(max_dist2), or -1; writes
  // its squared distance to *dist2 when found.
  int Nearest(const Eigen::Vector3f& q, float max_dist2, float* dist2) const;
  // Appends the indices of all points within `radius` of `q` to `out`.
  void Radius(const Eigen::Vector3f& q, float radius, std::vector<int>* out) const;

 private:
  struct Node {
    float split = 0;       // splitting coordinate (inner nodes)
    std::int32_t axis = -1;  // 0..2 for inner nodes, -1 for leaves
    std::int32_t left = 0;   // inner: child index; leaf: first point
    std::int32_t right = 0;  // inner: child index; leaf: one past the last point
  };
  int Build(int begin, int end, int leaf_size);
  void NearestIn(int node, const Eigen::Vector3f& q, float* best2, int* best) const;
  void RadiusIn(int node, const Eigen::Vector3f& q, float r2, std::vector<int>* out) const;

  Eigen::Matrix3Xf points_;     // (3 x N) in tree order
  std::vector<int> index_;      // tree order -> caller's column
  std::vector<Node> nodes_;
};

}  // namespace kg
